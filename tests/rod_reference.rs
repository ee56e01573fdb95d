//! The rod layer against reference values computed with mpmath (scripts in tests/data/).

use kirchhoff_audit::rod::maps::quartic_roots;
use kirchhoff_audit::tolerances::QUARTIC_ROOT_REL;

fn data(name: &str) -> Vec<Vec<String>> {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn quartic_positive_roots_match_mpmath() {
    let rows = data("quartic_roots.csv");
    assert!(rows.len() >= 10);
    for row in rows {
        let f = |i: usize| row[i].parse::<f64>().unwrap();
        let (a, b, tau0) = (f(0), f(1), f(2));
        let want: usize = row[3].parse().unwrap();
        let got = quartic_roots(a, b, tau0);
        assert_eq!(got.positive, want, "a={a} b={b} tau0={tau0}: {got:?}");
        let pos: Vec<f64> = got
            .k0_squared
            .iter()
            .copied()
            .filter(|&y| y > 0.0)
            .collect();
        for (k, y) in pos.iter().enumerate() {
            let r = f(4 + k);
            assert!(
                (y - r).abs() <= QUARTIC_ROOT_REL * r,
                "a={a} b={b}: {y} vs {r}"
            );
        }
    }
}
