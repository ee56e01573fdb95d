//! Prints the largest error of the lattice profiles against tests/data/lattice_profiles.csv
//! in units of ε·(1 + |φ|) (the quantity bounded by LATTICE_PHASE_ULPS).
use kirchhoff_audit::rod::params::RodParams;
use kirchhoff_audit::rod::profiles::TwistProfile;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string("tests/data/lattice_profiles.csv")?;
    let mut worst = [0.0f64; 4];
    for line in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let f = |i: usize| c[i].parse::<f64>().unwrap_or(f64::NAN);
        let p = RodParams::new(f(0), f(1), f(2), 0.0)?;
        let p = if c[3] == "m" {
            p.with_m(f(4))?
        } else {
            p.with_m1(f(4))?
        };
        let st = TwistProfile::smooth_lattice(p)?.state(f(5));
        let pr = TwistProfile::printed(p)?.state(f(5));
        let unit = f64::EPSILON * (1.0 + st.phi.abs());
        let errs = [
            (st.phi - f(6)).abs() / unit,
            (st.phi_s - f(7)).abs() / (unit * (1.0 + st.phi_ss.abs()) + f64::EPSILON * f(7).abs()),
            (st.phi_ss - f(8)).abs()
                / (unit * (1.0 + st.phi_sss.abs()) + f64::EPSILON * f(8).abs()),
            (pr.phi - f(9)).abs() / unit,
        ];
        for (w, e) in worst.iter_mut().zip(errs) {
            *w = w.max(e);
        }
    }
    println!("worst in units of ε(1+|φ|) [φ, φ_s, φ_ss, printed φ]: {worst:?}");
    Ok(())
}
