//! Claims (true or false, negatable): a positive root, a positive-definite constant,
//! compatibility with the six balance equations, an inequality at sample points.

use super::claims::*;
use super::env::Env;
use super::ledger::Entry;
use super::solve::*;
use super::step::*;
use super::value::*;

/// Carry out a first operation of this family.
pub(crate) fn first(
    op: &First,
    entry: &Entry,
    _printed: &Value,
    _mode: Mode,
    env: &Env,
) -> Result<Derived, StepError> {
    let ctx = env.ctx;
    match op {
        First::PositiveRoot {
            of: label,
            unknown,
            domain,
        } => {
            let e = &env.one_equation(label)?;
            plain(positive_root_claim(
                e,
                declared(unknown.name(), ctx)?,
                domain,
                ctx,
            )?)
        }
        First::Compatible {
            families,
            frame,
            assumptions,
        } => plain(super::compat::compatible_claim(
            families,
            frame,
            assumptions,
            &env.values,
            ctx,
            env.angle,
        )?),
        First::PositiveDefinite {
            constant,
            of: label,
            variables: (x, y),
            domain,
        } => {
            let eqs = eqs_of(&env.value(label)?)?;
            let value = solve_from(&eqs, *constant, 1, ctx)
                .ok_or(format!("{label} cannot be solved for {}", constant.name()))?;
            let vars = (declared(x.name(), ctx)?, declared(y.name(), ctx)?);
            plain(super::compat::positive_definite_claim(
                &value, *constant, vars, domain, ctx,
            )?)
        }
        First::Inequality(points) => plain(super::compat::inequality_claim(
            entry,
            points,
            &env.values,
            ctx,
        )?),
        other => lim(format!(
            "`{}` is not carried out here (an engine dispatch error)",
            other.keyword()
        )),
    }
}
