//! The numbers against the algebra's findings (as the lead's ledger states them), on the
//! same points: every (profile, equation) pair has an expected verdict, and a
//! disagreement fails. Expected: the corrected lattice and the corrected kink satisfy
//! the twist equation (eq:Krichhoff-helix-f3), its sine-Gordon form and the first
//! integral with their own C0, and fail the force balance (f1s, f2s, f3s); the printed
//! lattice and printed kink fail the twist equation; the untwisted helix satisfies all
//! six; the printed steps eq:comb-1 … eq:comb-poll2 all fail on the lattice, and on the
//! exact solution φ ≡ 0 comb-2 … comb-4 hold while comb-1 (misprint) and comb-5 (division
//! by sin 2φ) do not. Parameters on both sides of a = 1.

use kirchhoff_audit::rod::crosscheck::residual_rows;
use kirchhoff_audit::rod::numeric_class::NumericClass;
use kirchhoff_audit::rod::params::RodParams;

fn expected(profile: &str, label: &str, a: f64) -> Option<bool> {
    let twist = ["eq:Krichhoff-helix-f3", "eq:Krichhoff-helix-sg", "eq:phi_s"];
    let balance = [
        "eq:Krichhoff-helix-f1s",
        "eq:Krichhoff-helix-f2s",
        "eq:Krichhoff-helix-f3s",
    ];
    let defining = ["eq:Krichhoff-helix-f1", "eq:Krichhoff-helix-f2"];
    if defining.contains(&label) {
        return Some(true);
    }
    match profile {
        "smooth" | "kink-corrected" if twist.contains(&label) => Some(true),
        "smooth" | "kink-corrected" if balance.contains(&label) => Some(false),
        // eq:dens with the paper's C0 is the smooth lattice's own first integral for a < 1.
        "smooth" if label == "eq:dens" => Some(a < 1.0),
        "printed" | "kink-printed" if twist.contains(&label) => Some(false),
        "constant" if balance.contains(&label) || label == "eq:Krichhoff-helix-f3" => Some(true),
        // On the exact solution φ ≡ 0: comb-2 (the combination) and the steps after it hold
        // up to comb-4; comb-1 has a misprinted F2 and comb-5 divides by sin 2φ = 0.
        "constant"
            if [
                "eq:comb-2",
                "eq:comb-3",
                "eq:comb-4",
                "eq:comb-1[derived]",
                "eq:comb-3[derived]",
                "eq:comb-4[derived]",
            ]
            .contains(&label) =>
        {
            Some(true)
        }
        "constant" if ["eq:comb-1", "eq:comb-5", "eq:comb-5[derived]"].contains(&label) => {
            Some(false)
        }
        // Every step of the compatibility argument fails on the lattice.
        "smooth" if label.starts_with("eq:comb-") => Some(false),
        _ => None,
    }
}

#[test]
fn numbers_agree_with_the_algebra_on_every_entry() {
    let mut checked = 0;
    for (a, b, k0, tau0, mu) in [
        (0.5, 1.3, 0.8, 0.4, 0.6),
        (1.7, 1.3, 0.8, -0.4, 0.9),
        (0.2, 0.05, 2.0, 1.0, 0.99),
    ] {
        let p = RodParams::new(a, b, k0, tau0)
            .unwrap()
            .with_modulus(mu)
            .unwrap();
        for row in residual_rows(&p) {
            if let Some(want) = expected(row.profile, row.label, a) {
                let got = row.class.is_rounding();
                assert_eq!(
                    got, want,
                    "a={a}: {} {} = {:e} ({:?})",
                    row.profile, row.label, row.max_scaled, row.class
                );
                assert!(!matches!(row.class, NumericClass::Undecided(_)), "{row:?}");
                checked += 1;
            }
        }
    }
    assert!(checked >= 3 * 25, "only {checked} pairs checked");
}
