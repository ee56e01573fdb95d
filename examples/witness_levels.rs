//! Prints the witness drifts and residual levels for a few profiles (used to choose and
//! report the bounds in `tolerances.rs`).
use kirchhoff_audit::rod::ode::Tolerances;
use kirchhoff_audit::rod::params::RodParams;
use kirchhoff_audit::rod::profiles::TwistProfile;
use kirchhoff_audit::rod::witness::{full_witness, reduced_witness};

fn main() {
    let tol = Tolerances::default();
    for a in [0.5, 1.7] {
        let pr = RodParams::new(a, 1.3, 0.8, 0.4).unwrap();
        let c = TwistProfile::constant(pr);
        println!(
            "a={a} constant full {:?}",
            full_witness(&c, 0.0, 200.0, 200, &tol).unwrap()
        );
        let k = TwistProfile::kink_corrected(pr).unwrap();
        let s0 = k.length_scale().unwrap();
        println!(
            "a={a} kink reduced {:?}",
            reduced_witness(&k, -8.0 * s0, 16.0 * s0, 100, &tol).unwrap()
        );
        println!(
            "a={a} kink full {:?}",
            full_witness(&k, -4.0 * s0, 8.0 * s0, 100, &tol).unwrap()
        );
    }
}
