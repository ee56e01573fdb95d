#[test]
fn print_audit() {
    let text = std::fs::read_to_string("derivations/dandoloff-grahovski/ledger.txt").unwrap();
    let ledger = kirchhoff_audit::audit::parse_ledger(&text).unwrap();
    let audit = kirchhoff_audit::audit::run(&ledger).unwrap_or_else(|e| panic!("{e}"));
    for e in &audit.entries {
        let exp = e
            .expect
            .map(|(l, g)| format!("{l}/{g}"))
            .unwrap_or_default();
        println!(
            "{:24} {:10} {:10} exp {:22} | {} || LOCAL: {}",
            e.label,
            e.local.as_str(),
            e.global.as_str(),
            exp,
            e.note,
            e.local_note
        );
    }
    println!("CENTRAL: {}", audit.central_answer);
}

#[test]
fn debug_entries() {
    let text = std::fs::read_to_string("derivations/dandoloff-grahovski/ledger.txt").unwrap();
    let ledger = kirchhoff_audit::audit::parse_ledger(&text).unwrap();
    let audit = kirchhoff_audit::audit::run(&ledger).unwrap_or_else(|e| panic!("{e}"));
    for e in &audit.entries {
        if [
            "eq:compat-cond3",
            "kink-s0-energy",
            "kink-incompatible",
            "eq:comb-3",
        ]
        .contains(&e.label.as_str())
        {
            println!(
                "{}: printed {} \n   derived {:?}\n   local {:?}\n   diff {:?}",
                e.label,
                e.printed_plain,
                e.derived_plain,
                e.derived_local_plain,
                e.difference_plain
            );
        }
    }
}

#[test]
fn debug_cc3() {
    use kirchhoff_audit::algebra::*;
    let text = std::fs::read_to_string("derivations/dandoloff-grahovski/ledger.txt").unwrap();
    let ledger = kirchhoff_audit::audit::parse_ledger(&text).unwrap();
    let ctx = kirchhoff_audit::audit::engine::build_context(&ledger).unwrap();
    let (_, p) = parse_equations(
        "C0 = (1 - a)/b*k0^2*(mp/m)^2 = b*tau0^2/12 + ((1 - a)/4 + b/2)*k0^2",
        Pos { line: 1, col: 1 },
        &ctx,
    )
    .unwrap();
    let d = parse(
        "1/4*a*k0^2 - 1/2*b*k0^2 - 1/12*b*tau0^2 - 1/4*k0^2 + C0",
        &ctx,
    )
    .unwrap();
    println!(
        "p2 = {:?}\nd2 = {:?}\nprop = {:?}",
        p[1],
        d,
        proportionality(&p[1], &d, &ctx)
    );
}
