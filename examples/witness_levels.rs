//! Prints the measured levels behind the bounds in `tolerances.rs`: the largest scaled
//! residual of each equation for each profile, and the drift of both ODE witnesses with
//! their error estimates, over `PERIODS` periods (argument 1, default 100).
use kirchhoff_audit::rod::ode::Tolerances;
use kirchhoff_audit::rod::params::RodParams;
use kirchhoff_audit::rod::profiles::{ProfileKind, TwistProfile};
use kirchhoff_audit::rod::residuals::{Equation, residual_of, standard_residuals};
use kirchhoff_audit::rod::witness::{full_witness, reduced_witness};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let periods: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse())
        .transpose()?
        .unwrap_or(100.0);
    let tol = Tolerances::default();
    println!("| a | profile | f1s | f2s | f3s | f3 | sg | phi_s |");
    for a in [0.5, 1.7] {
        let pr = RodParams::new(a, 1.3, 0.8, 0.4)?.with_modulus(0.9)?;
        for kind in [
            ProfileKind::Smooth,
            ProfileKind::Printed,
            ProfileKind::Constant,
            ProfileKind::KinkCorrected,
            ProfileKind::KinkPrinted,
        ] {
            let p = TwistProfile::new(kind, pr)?;
            let r = standard_residuals(&p);
            let v: Vec<String> = [
                Equation::F1s,
                Equation::F2s,
                Equation::F3s,
                Equation::F3,
                Equation::SineGordon,
                Equation::FirstIntegralCorrectedC0,
            ]
            .iter()
            .map(|&q| format!("{:.1e}", residual_of(&r, q)))
            .collect();
            println!("| {a} | {} | {} |", kind.name(), v.join(" | "));
        }
    }
    for a in [0.5, 1.7] {
        let pr = RodParams::new(a, 1.3, 0.8, 0.4)?.with_modulus(0.9)?;
        let smooth = TwistProfile::smooth_lattice(pr)?;
        let d = smooth.length_scale().ok_or("no period")?;
        let n = (periods * 4.0) as usize;
        let w = reduced_witness(&smooth, 0.0, periods * d, n, &tol)?;
        println!("a={a} smooth, reduced, {periods} periods: {w:?}");
        let w = reduced_witness(&TwistProfile::printed(pr)?, 0.0, periods * d, n, &tol)?;
        println!("a={a} printed, reduced, {periods} periods: {w:?}");
        let w = full_witness(&smooth, 0.0, periods * d, n, &tol)?;
        println!("a={a} smooth, full, {periods} periods: {w:?}");
        let w = full_witness(&TwistProfile::constant(pr), 0.0, periods * d, n, &tol)?;
        println!("a={a} constant, full, {periods} periods: {w:?}");
    }
    Ok(())
}
