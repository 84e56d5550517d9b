//! Reuse of earlier n-ary nodes when a sum or product is emitted.
//!
//! Flat, canonical sums and products make equal expressions share one node,
//! but they hide partial overlaps: `t15 = qd3 − t2 − t3` recomputes
//! `t4 = t2 + t3`, and `qd0·qd0·s1·c1` recomputes `qd0·s1`. This pass, run
//! per generated function over the nodes it evaluates, rewrites each sum as
//! `c·(an earlier sum) + the remaining terms` (the earlier one's terms a
//! subset at one coefficient ratio, or the same terms with another
//! constant: `t42 = t38 − 7.0e-5`; never subtracting a term the earlier
//! one has and this one lacks) and each product as `(an earlier
//! product) · the remaining factors`, choosing the earlier node that saves
//! the most operations (weighed with the rules of [`crate::cost`]). The
//! lowered program ([`crate::lower`]) follows the plan, so emission and the
//! operation counts do.
//!
//! Products then share factors that are no node: a pair of factors (`qd0 ·
//! qd0`, `c_q0 · c_q1`) occurring in two or more emitted products of three or
//! more factors becomes a new temporary ([`Shared`]) that those products
//! read instead, the pair saving the most chosen first, while one saves.

use std::cmp::Reverse;
use std::collections::{BTreeSet, HashMap};

use crate::cost;
use crate::expr::{Graph, Id, Node};

/// How a sum is computed from an earlier one.
#[derive(Clone, Debug, PartialEq)]
pub struct SumPlan {
    /// The earlier sum.
    pub base: Id,
    /// The earlier sum's coefficient in this one (±1 when the shared terms
    /// have the same coefficients, or their common ratio).
    pub scale: f64,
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

/// A factor of an emitted product: a node or a shared temporary.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Factor {
    /// The value of a node.
    Node(Id),
    /// [`Plan::shared`]`[k]`.
    Shared(usize),
}

/// A temporary no node is: the product of two factors, shared by products.
#[derive(Clone, Debug, PartialEq)]
pub struct Shared {
    /// The two factors (a shared one is an earlier one).
    pub factors: [Factor; 2],
    /// Evaluated just before this node, its first reader (or its first
    /// reader's, when read by a later shared temporary).
    pub before: Id,
}

/// A term of an emitted sum: a node or a shared sum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Term {
    /// The value of a node.
    Node(Id),
    /// [`Plan::shared_sums`]`[k]`.
    Shared(usize),
}

/// A temporary no node is: `a ± b`, shared by sums holding `c·a ± c·b`.
#[derive(Clone, Debug, PartialEq)]
pub struct SharedSum {
    /// `a`, `b` (a shared one is an earlier one).
    pub terms: [Term; 2],
    /// `b`'s coefficient, `±1`.
    pub sign: f64,
    /// Evaluated just before this node (as [`Shared::before`]).
    pub before: Id,
}

/// A sum reading shared sums, as emitted.
#[derive(Clone, Debug, PartialEq)]
pub struct TermsPlan {
    /// `(term, coefficient)`, in order.
    pub terms: Vec<(Term, f64)>,
    /// The constant term.
    pub constant: f64,
}

/// The rewrites of one function.
#[derive(Clone, Debug, Default)]
pub struct Plan {
    /// Sums computed from earlier sums.
    pub sums: HashMap<Id, SumPlan>,
    /// Products computed from earlier products.
    pub prods: HashMap<Id, ProdPlan>,
    /// Products reading shared temporaries: their factors as emitted (a
    /// power repeated), in place of [`Plan::prods`].
    pub factored: HashMap<Id, Vec<Factor>>,
    /// The shared temporaries, in the order they are evaluated.
    pub shared: Vec<Shared>,
    /// Sums reading shared sums, in place of [`Plan::sums`].
    pub summed: HashMap<Id, TermsPlan>,
    /// The shared sums, in the order they are evaluated.
    pub shared_sums: Vec<SharedSum>,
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
    share_factors(graph, order, &mut plan);
    share_terms(graph, order, &mut plan);
    plan
}

/// A pair of terms `(a, b, b's sign)`, `a < b`: the sub-sum `a ± b`.
type TermPair = (Term, Term, bool);

/// How often each pair occurs, and the pairs occurring at least twice
/// ordered by (count, then the smallest pair first): the last is the one to
/// share next. Deterministic: no decision reads a hash map's order.
struct PairCounts<P> {
    count: HashMap<P, usize>,
    queue: BTreeSet<(usize, Reverse<P>)>,
}

impl<P> Default for PairCounts<P> {
    fn default() -> Self {
        PairCounts {
            count: HashMap::new(),
            queue: BTreeSet::new(),
        }
    }
}

impl<P: Copy + Ord + std::hash::Hash> PairCounts<P> {
    /// Counts `by` more (`add`) or fewer occurrences of `pair`.
    fn change(&mut self, pair: P, by: usize, add: bool) {
        let c = self.count.entry(pair).or_insert(0);
        if *c >= 2 {
            self.queue.remove(&(*c, Reverse(pair)));
        }
        if add {
            *c += by;
        } else {
            *c -= by;
        }
        if *c >= 2 {
            self.queue.insert((*c, Reverse(pair)));
        }
    }

    /// The most frequent pair occurring at least twice, and its count.
    fn best(&self) -> Option<(usize, P)> {
        self.queue.last().map(|&(c, Reverse(p))| (c, p))
    }
}

/// Calls `f(pair)` for each pair of terms of a sum of three or more terms
/// whose coefficients share a magnitude (`c·a ± c·b`).
fn term_pairs(terms: &[(Term, f64)], mut f: impl FnMut(TermPair)) {
    if terms.len() < 3 {
        return;
    }
    // A non-finite coefficient (a constant pivot of zero, 1/0, on a
    // degenerate model) pairs with nothing: NaN equals no coefficient.
    let mut by_size: Vec<(u64, Term, f64)> = terms
        .iter()
        .filter(|(_, c)| c.is_finite())
        .map(|&(t, c)| (c.abs().to_bits(), t, c))
        .collect();
    by_size.sort_unstable_by_key(|x| (x.0, x.1));
    for (i, &(m, a, ca)) in by_size.iter().enumerate() {
        for &(n, b, cb) in &by_size[i + 1..] {
            if n != m {
                break;
            }
            f((a, b, cb != ca));
        }
    }
}

/// Introduces the shared sums ([`SharedSum`]) as [`share_factors`] does the
/// shared products: the sub-sum `a ± b` occurring (scaled) in the most
/// emitted sums of three or more terms, while it occurs at least twice (one
/// addition for it; each occurrence saves an addition and costs no
/// multiplication more). Sums repeating a term are left alone.
fn share_terms(graph: &Graph, order: &[usize], plan: &mut Plan) {
    let mut sums: Vec<(usize, Id, TermsPlan)> = Vec::new();
    for (pos, &i) in order.iter().enumerate() {
        let id = Id(i as u32);
        let Node::Sum { constant, terms } = graph.node(id) else {
            continue;
        };
        let form = match plan.sums.get(&id) {
            Some(p) => TermsPlan {
                terms: std::iter::once((Term::Node(p.base), p.scale))
                    .chain(p.rest.iter().map(|&(t, c)| (Term::Node(t), c)))
                    .collect(),
                constant: p.constant,
            },
            None => TermsPlan {
                terms: terms
                    .iter()
                    .map(|&(t, c)| (Term::Node(t), c.get()))
                    .collect(),
                constant: constant.get(),
            },
        };
        if form.terms.len() < 3 {
            continue;
        }
        let mut ts: Vec<Term> = form.terms.iter().map(|t| t.0).collect();
        ts.sort_unstable();
        ts.dedup();
        if ts.len() == form.terms.len() {
            sums.push((pos, id, form));
        }
    }
    if sums.len() < 2 {
        return;
    }
    let mut counts: PairCounts<TermPair> = PairCounts::default();
    let mut holders: HashMap<Term, Vec<usize>> = HashMap::new();
    let update = |counts: &mut PairCounts<TermPair>, terms: &[(Term, f64)], add: bool| {
        term_pairs(terms, |pair| counts.change(pair, 1, add));
    };
    for (k, (_, _, form)) in sums.iter().enumerate() {
        update(&mut counts, &form.terms, true);
        for &(t, _) in &form.terms {
            holders.entry(t).or_default().push(k);
        }
    }
    let holds = |form: &TermsPlan, t: Term| form.terms.iter().position(|x| x.0 == t);
    let mut changed = vec![false; sums.len()];
    while let Some((occurrences, (a, b, negative))) = counts.best() {
        let sign = if negative { -1.0 } else { 1.0 };
        let s = Term::Shared(plan.shared_sums.len());
        plan.shared_sums.push(SharedSum {
            terms: [a, b],
            sign,
            before: Id(0),
        });
        let key = if holders[&a].len() <= holders[&b].len() {
            a
        } else {
            b
        };
        let mut list = holders.remove(&key).unwrap_or_default();
        list.retain(|&k| holds(&sums[k].2, key).is_some());
        let mut replaced = 0;
        for &k in &list {
            let form = &sums[k].2;
            let (Some(i), Some(j)) = (holds(form, a), holds(form, b)) else {
                continue;
            };
            let (ca, cb) = (form.terms[i].1, form.terms[j].1);
            if form.terms.len() < 3 || cb != sign * ca {
                continue;
            }
            update(&mut counts, &sums[k].2.terms, false);
            let terms = &mut sums[k].2.terms;
            terms[i] = (s, ca);
            terms.remove(j);
            update(&mut counts, &sums[k].2.terms, true);
            changed[k] = true;
            holders.entry(s).or_default().push(k);
            replaced += 1;
        }
        assert_eq!(replaced, occurrences, "the pair counts follow the sums");
        list.retain(|&k| holds(&sums[k].2, key).is_some());
        holders.insert(key, list);
    }
    let mut first = vec![usize::MAX; plan.shared_sums.len()];
    for (k, (pos, id, form)) in sums.into_iter().enumerate() {
        if !changed[k] {
            continue;
        }
        for &(t, _) in &form.terms {
            if let Term::Shared(j) = t {
                first[j] = first[j].min(pos);
            }
        }
        plan.summed.insert(id, form);
    }
    for j in (0..plan.shared_sums.len()).rev() {
        assert!(first[j] != usize::MAX, "a shared sum is read");
        for t in plan.shared_sums[j].terms {
            if let Term::Shared(i) = t {
                first[i] = first[i].min(first[j]);
            }
        }
        plan.shared_sums[j].before = Id(order[first[j]] as u32);
    }
}

/// A pair of factors, the smaller first.
type Pair = (Factor, Factor);

/// Calls `f(pair, occurrences)` for each pair of factors of `factors`
/// (sorted) that a shared temporary could replace: a product of three or
/// more factors; `(a, a)` occurs `⌊mₐ/2⌋` times, `(a, b)` `min(mₐ, m_b)`.
fn pairs(factors: &[Factor], mut f: impl FnMut(Pair, usize)) {
    if factors.len() < 3 {
        return;
    }
    let mut runs: Vec<(Factor, usize)> = Vec::with_capacity(factors.len());
    for &x in factors {
        match runs.last_mut() {
            Some((y, m)) if *y == x => *m += 1,
            _ => runs.push((x, 1)),
        }
    }
    for (i, &(a, ma)) in runs.iter().enumerate() {
        if ma >= 2 {
            f((a, a), ma / 2);
        }
        for &(b, mb) in &runs[i + 1..] {
            f((a, b), ma.min(mb));
        }
    }
}

/// Introduces the shared temporaries ([`Shared`]): greedily, the pair of
/// factors with the most occurrences in the emitted products (ties: the
/// smallest pair), while it occurs at least twice (one multiplication for
/// the temporary, one saved per occurrence). Each choice saves, so the
/// rounds are bounded by the products' multiplications.
fn share_factors(graph: &Graph, order: &[usize], plan: &mut Plan) {
    // The emitted products: (position in `order`, node, factors sorted).
    let mut prods: Vec<(usize, Id, Vec<Factor>)> = Vec::new();
    for (pos, &i) in order.iter().enumerate() {
        let id = Id(i as u32);
        let Node::Prod(factors) = graph.node(id) else {
            continue;
        };
        if factors[0].1 < 0 {
            continue;
        }
        let mut fs: Vec<Factor> = match plan.prods.get(&id) {
            Some(p) => std::iter::once(Factor::Node(p.base))
                .chain(
                    p.rest
                        .iter()
                        .flat_map(|&(f, e)| std::iter::repeat_n(Factor::Node(f), e as usize)),
                )
                .collect(),
            None => factors
                .iter()
                .flat_map(|&(f, e)| std::iter::repeat_n(Factor::Node(f), e as usize))
                .collect(),
        };
        if fs.len() >= 3 {
            fs.sort_unstable();
            prods.push((pos, id, fs));
        }
    }
    if prods.len() < 2 {
        return;
    }
    let mut counts: PairCounts<Pair> = PairCounts::default();
    // factor → the products that hold (or held) it.
    let mut holders: HashMap<Factor, Vec<usize>> = HashMap::new();
    let update = |counts: &mut PairCounts<Pair>, factors: &[Factor], add: bool| {
        pairs(factors, |pair, m| counts.change(pair, m, add));
    };
    for (k, (_, _, fs)) in prods.iter().enumerate() {
        update(&mut counts, fs, true);
        let mut last = None;
        for &f in fs {
            if last != Some(f) {
                holders.entry(f).or_default().push(k);
                last = Some(f);
            }
        }
    }
    let mut changed = vec![false; prods.len()];
    while let Some((occurrences, (a, b))) = counts.best() {
        let s = Factor::Shared(plan.shared.len());
        plan.shared.push(Shared {
            factors: [a, b],
            before: Id(0),
        });
        // The products holding the rarer factor (pruned of former holders).
        let key = if holders[&a].len() <= holders[&b].len() {
            a
        } else {
            b
        };
        let mut list = holders.remove(&key).unwrap_or_default();
        list.retain(|&k| prods[k].2.binary_search(&key).is_ok());
        let mut replaced = 0;
        for &k in &list {
            let fs = &prods[k].2;
            let (ma, mb) = (
                fs.iter().filter(|&&f| f == a).count(),
                fs.iter().filter(|&&f| f == b).count(),
            );
            let m = if a == b { ma / 2 } else { ma.min(mb) };
            if m == 0 || fs.len() < 3 {
                continue;
            }
            update(&mut counts, &prods[k].2, false);
            let fs = &mut prods[k].2;
            let (mut ra, mut rb) = (m, m);
            fs.retain(|&f| {
                if f == a && ra > 0 {
                    ra -= 1;
                    false
                } else if f == b && rb > 0 {
                    rb -= 1;
                    false
                } else {
                    true
                }
            });
            fs.extend(std::iter::repeat_n(s, m));
            fs.sort_unstable();
            update(&mut counts, &prods[k].2, true);
            changed[k] = true;
            holders.entry(s).or_default().push(k);
            replaced += m;
        }
        assert_eq!(replaced, occurrences, "the pair counts follow the products");
        list.retain(|&k| prods[k].2.binary_search(&key).is_ok());
        holders.insert(key, list);
    }
    // Where each shared temporary goes: before its first reader.
    let mut first = vec![usize::MAX; plan.shared.len()];
    for (k, (pos, id, fs)) in prods.into_iter().enumerate() {
        if !changed[k] {
            continue;
        }
        for &f in &fs {
            if let Factor::Shared(j) = f {
                first[j] = first[j].min(pos);
            }
        }
        plan.factored.insert(id, fs);
    }
    for j in (0..plan.shared.len()).rev() {
        assert!(first[j] != usize::MAX, "a shared temporary is read");
        for f in plan.shared[j].factors {
            if let Factor::Shared(i) = f {
                first[i] = first[i].min(first[j]);
            }
        }
        plan.shared[j].before = Id(order[first[j]] as u32);
    }
}

/// `terms + constant` as `scale·base + rest` (`rest`: the terms `base`
/// lacks, and a constant), when `base`'s terms are a subset with one ratio of
/// coefficients, `scale`: `c·(a + b) + x` from `a + b`, `a + b + 0.5` from
/// `a + b`. Never `base − x` for a term `x` the base holds and this sum
/// lacks (cancellation; `∞ − ∞`). Returns the operations saved, if any
/// (weighed with the rules of [`crate::cost`]).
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
    // One walk over both sorted term lists: every term of the base must be
    // one of this sum's, at one ratio of coefficients (`scale`); the others
    // are the rest. Subtracting a term the base holds and this sum lacks
    // would cancel (catastrophically when that term is large) and turn an
    // infinite term into NaN where the sum itself is finite.
    let mut scale = 0.0;
    let mut rest: Vec<(Id, f64)> = Vec::with_capacity(terms.len());
    let mut j = 0;
    for &(t, c) in terms {
        if j < bt.len() && bt[j].0 == t {
            let s = c.get() / bt[j].1.get();
            if !s.is_finite() || (scale != 0.0 && s != scale) {
                return None;
            }
            scale = s;
            j += 1;
        } else if j < bt.len() && bt[j].0 < t {
            return None;
        } else {
            rest.push((t, c.get()));
        }
    }
    if j < bt.len() || scale == 0.0 {
        return None;
    }
    let rest_constant = constant - scale * b0.get();
    let own_coefficients: Vec<f64> = terms.iter().map(|t| t.1.get()).collect();
    let own = cost::sum(&own_coefficients, constant).total();
    // As emitted: `scale·base`, then the rest.
    let reused_coefficients: Vec<f64> = std::iter::once(scale)
        .chain(rest.iter().map(|r| r.1))
        .collect();
    let reused = cost::sum(&reused_coefficients, rest_constant).total();
    (reused < own).then(|| {
        (
            own - reused,
            SumPlan {
                base,
                scale,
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Terms pair only with equal-magnitude finite coefficients: NaN (a
    /// folded 1/0 of a degenerate model) pairs with nothing, or the sharing
    /// would count pairs it cannot replace.
    #[test]
    fn a_non_finite_coefficient_pairs_with_nothing() {
        let t = |i: u32| Term::Node(Id(i));
        let mut pairs = Vec::new();
        term_pairs(&[(t(1), f64::NAN), (t(2), f64::NAN), (t(3), 1.0)], |p| {
            pairs.push(p)
        });
        assert!(pairs.is_empty(), "{pairs:?}");
        term_pairs(&[(t(1), 2.0), (t(2), -2.0), (t(3), 1.0)], |p| pairs.push(p));
        assert_eq!(pairs, [(t(1), t(2), true)]);
    }

    /// The plan of `own` on `base`, with the operations it saves.
    fn planned(g: &Graph, own: Id, base: Id) -> Option<(usize, SumPlan)> {
        let Node::Sum { constant, terms } = g.node(own) else {
            panic!("a sum")
        };
        match_sum(g, terms, constant.get(), base)
    }

    /// A sum that differs from an earlier one only in its constant is one
    /// addition (`t42 = t38 − 7.0e-5`, not `mul_add(0.014, t16, t37) − 7.0e-5`
    /// again); a scaled copy is one multiply–add.
    #[test]
    fn a_sum_differing_in_its_constant_or_its_scale_reuses_the_earlier_one() {
        let mut g = Graph::new();
        let v: Vec<_> = (0..4).map(|k| g.var(crate::expr::Var::Q(k))).collect();
        let base = g.linear(0.0, &[(v[0], 0.014), (v[1], 1.0), (v[2], 1.0)]);
        let shifted = g.linear(-7.0e-5, &[(v[0], 0.014), (v[1], 1.0), (v[2], 1.0)]);
        let (saved, p) = planned(&g, shifted, base).expect("reused");
        assert_eq!(
            (p.base, p.scale, p.rest.len(), p.constant),
            (base, 1.0, 0, -7.0e-5)
        );
        assert_eq!(saved, 3, "a multiplication and three additions become one");
        let terms = [(v[0], 0.028), (v[1], 2.0), (v[2], 2.0), (v[3], -1.0)];
        let scaled = g.linear(0.5, &terms);
        let (saved, p) = planned(&g, scaled, base).expect("reused");
        assert_eq!(
            (p.scale, p.rest.as_slice(), p.constant),
            (2.0, &[(v[3], -1.0)][..], 0.5)
        );
        assert_eq!(saved, 4, "seven operations become 2·base − q3 + 0.5");
    }

    /// An earlier sum holding a term this one lacks is never used:
    /// `(a + b + x) − x` cancels, and gives NaN at `x = ∞` where `a + b` is
    /// finite (a control law at a singularity); one ratio must hold over
    /// the shared terms.
    #[test]
    fn an_earlier_superset_is_not_used() {
        let mut g = Graph::new();
        let v: Vec<_> = (0..5).map(|k| g.var(crate::expr::Var::Q(k))).collect();
        let all: Vec<(Id, f64)> = v.iter().map(|&x| (x, 1.0)).collect();
        let base = g.linear(0.0, &all);
        let four = g.linear(0.0, &all[..4]);
        assert!(planned(&g, four, base).is_none());
        let sub = g.linear(0.0, &all[..2]);
        let mixed = g.linear(0.0, &[(v[0], 1.0), (v[1], 2.0), (v[2], 1.0), (v[3], 1.0)]);
        assert!(planned(&g, mixed, sub).is_none(), "no one ratio");
        let (_, p) = planned(&g, four, sub).expect("a + b + c + d from a + b");
        assert_eq!(p.rest, [(v[2], 1.0), (v[3], 1.0)]);
    }
}
