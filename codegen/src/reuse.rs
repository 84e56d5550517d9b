//! Reuse of earlier n-ary nodes when a sum or product is emitted.
//!
//! Flat, canonical sums and products make equal expressions share one node,
//! but they hide partial overlaps: `t15 = qd3 − t2 − t3` recomputes
//! `t4 = t2 + t3`, and `qd0·qd0·s1·c1` recomputes `qd0·s1`. This pass, run
//! per generated function over the nodes it evaluates, rewrites each sum as
//! `±(an earlier sum) + the remaining terms` and each product as `(an earlier
//! product) · the remaining factors`, choosing the earlier node that saves
//! the most operations (weighed with the rules of [`crate::cost`]). The
//! lowered program ([`crate::lower`]) follows the plan, so emission and the
//! operation counts do.

use std::collections::HashMap;

use crate::cost;
use crate::expr::{Graph, Id, Node};

/// How a sum is computed from an earlier one.
#[derive(Clone, Debug, PartialEq)]
pub struct SumPlan {
    /// The earlier sum.
    pub base: Id,
    /// `±1`: the earlier sum's sign in this one.
    pub sign: f64,
    /// Terms left to add, `(term, coefficient)`.
    pub rest: Vec<(Id, f64)>,
    /// Constant left to add.
    pub constant: f64,
}

/// How a product is computed from an earlier one.
#[derive(Clone, Debug, PartialEq)]
pub struct ProdPlan {
    /// The earlier product.
    pub base: Id,
    /// Factors left to multiply, `(factor, exponent)`.
    pub rest: Vec<(Id, i32)>,
}

/// The rewrites of one function.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// Sums computed from earlier sums.
    pub sums: HashMap<Id, SumPlan>,
    /// Products computed from earlier products.
    pub prods: HashMap<Id, ProdPlan>,
}

/// Plans the nodes of `order` (each evaluated once, in that order).
pub fn plan(graph: &Graph, order: &[usize]) -> Plan {
    let mut plan = Plan::default();
    // term → earlier multi-term sums containing it; factor → earlier products.
    let mut sums_with: HashMap<Id, Vec<Id>> = HashMap::new();
    let mut prods_with: HashMap<Id, Vec<Id>> = HashMap::new();
    for &i in order {
        let id = Id(i as u32);
        match graph.node(id) {
            Node::Sum { constant, terms } if terms.len() >= 2 => {
                let mut best: Option<(usize, SumPlan)> = None;
                let mut seen = Vec::new();
                for (t, _) in terms.iter() {
                    for &b in sums_with.get(t).map_or(&[][..], |v| v.as_slice()) {
                        if seen.contains(&b) {
                            continue;
                        }
                        seen.push(b);
                        if let Some((saving, p)) = match_sum(graph, terms, constant.get(), b)
                            && best.as_ref().is_none_or(|(s, _)| saving > *s)
                        {
                            best = Some((saving, p));
                        }
                    }
                }
                if let Some((saving, p)) = best
                    && saving > 0
                {
                    plan.sums.insert(id, p);
                }
                for (t, _) in terms.iter() {
                    sums_with.entry(*t).or_default().push(id);
                }
            }
            Node::Prod(factors) if factors[0].1 > 0 => {
                let mut best: Option<(usize, ProdPlan)> = None;
                let mut seen = Vec::new();
                for (f, _) in factors.iter() {
                    for &b in prods_with.get(f).map_or(&[][..], |v| v.as_slice()) {
                        if seen.contains(&b) {
                            continue;
                        }
                        seen.push(b);
                        if let Some((saving, p)) = match_prod(graph, factors, b)
                            && best.as_ref().is_none_or(|(s, _)| saving > *s)
                        {
                            best = Some((saving, p));
                        }
                    }
                }
                if let Some((saving, p)) = best
                    && saving > 0
                {
                    plan.prods.insert(id, p);
                }
                for (f, _) in factors.iter() {
                    prods_with.entry(*f).or_default().push(id);
                }
            }
            _ => {}
        }
    }
    plan
}

/// `terms + constant` as `sign·base + rest`, when `base`'s terms are a subset
/// with coefficients all equal (sign +1) or all opposite (sign −1); returns
/// the operations saved.
fn match_sum(
    graph: &Graph,
    terms: &[(Id, crate::expr::Num)],
    constant: f64,
    base: Id,
) -> Option<(usize, SumPlan)> {
    let Node::Sum {
        constant: b0,
        terms: bt,
    } = graph.node(base)
    else {
        return None;
    };
    if bt.len() >= terms.len() && b0.get() == 0.0 {
        return None;
    }
    let mut sign = 0.0;
    let mut rest: Vec<(Id, f64)> = Vec::with_capacity(terms.len());
    let mut j = 0;
    for &(t, c) in terms {
        if j < bt.len() && bt[j].0 == t {
            let s = c.get() / bt[j].1.get();
            if (s != 1.0 && s != -1.0) || (sign != 0.0 && s != sign) {
                return None;
            }
            sign = s;
            j += 1;
        } else {
            if j < bt.len() && bt[j].0 < t {
                return None;
            }
            rest.push((t, c.get()));
        }
    }
    if j < bt.len() || sign == 0.0 {
        return None;
    }
    let rest_constant = constant - sign * b0.get();
    let own_coefficients: Vec<f64> = terms.iter().map(|t| t.1.get()).collect();
    let own = cost::sum(&own_coefficients, constant).total();
    // As emitted: `±base` (coefficient ±1), then the rest.
    let reused_coefficients: Vec<f64> = std::iter::once(sign)
        .chain(rest.iter().map(|r| r.1))
        .collect();
    let reused = cost::sum(&reused_coefficients, rest_constant).total();
    (reused < own).then(|| {
        (
            own - reused,
            SumPlan {
                base,
                sign,
                rest,
                constant: rest_constant,
            },
        )
    })
}

/// `factors` as `base · rest` when `base`'s factors are a sub-multiset.
fn match_prod(graph: &Graph, factors: &[(Id, i32)], base: Id) -> Option<(usize, ProdPlan)> {
    let Node::Prod(bf) = graph.node(base) else {
        return None;
    };
    if bf[0].1 < 0 {
        return None;
    }
    let mut rest = Vec::with_capacity(factors.len());
    let mut j = 0;
    for &(f, e) in factors {
        if j < bf.len() && bf[j].0 == f {
            if bf[j].1 > e {
                return None;
            }
            if e > bf[j].1 {
                rest.push((f, e - bf[j].1));
            }
            j += 1;
        } else {
            if j < bf.len() && bf[j].0 < f {
                return None;
            }
            rest.push((f, e));
        }
    }
    if j < bf.len() || rest.is_empty() {
        return None;
    }
    let degree = |fs: &[(Id, i32)]| fs.iter().map(|f| f.1 as usize).sum::<usize>();
    let own = cost::product(degree(factors)).total();
    // As emitted: `base`, then each remaining factor.
    let reused = cost::product(1 + degree(&rest)).total();
    (reused < own).then(|| (own - reused, ProdPlan { base, rest }))
}
