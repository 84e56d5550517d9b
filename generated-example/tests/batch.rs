//! `kinodyn::batch::{run, map, par_run, par_map}` over the Panda's 4- and
//! 8-lane batch functions: every result, for a sample count that leaves a
//! remainder in both widths, has the bits of the scalar function on that
//! sample.
use generated_example::panda::Panda;
use generated_example::panda_batch4::PandaBatch4 as P4;
use generated_example::panda_batch8::PandaBatch8 as P8;
use kinodyn::Samples;
use kinodyn::batch::{map, par_map, par_run, run};

/// 1003 = 8 · 125 + 3: the last chunk is padded in both widths, and the
/// parallel helpers cut more than one block.
const COUNT: usize = 1003;

/// The values' `Debug` text: shortest round-trip numbers, so equal text is
/// equal bits (-0.0 included), NaN payloads aside.
fn bits<T: std::fmt::Debug>(values: &[T]) -> Vec<String> {
    values.iter().map(|v| format!("{v:?}")).collect()
}

#[test]
fn every_helper_gives_the_scalar_bits() {
    let s = Samples::<7>::random::<Panda>(COUNT, 5);
    let n = COUNT;

    let want: Vec<_> = (0..n)
        .map(|i| Panda::inverse_dynamics(&s.q[i], &s.qd[i], &s.qdd[i]))
        .collect();
    let args = (&s.q, &s.qd, &s.qdd);
    let mut out = vec![[f64::NAN; 7]; n];
    run(P4::inverse_dynamics_batch, args, &mut out).unwrap();
    assert_eq!(bits(&out), bits(&want));
    let mut out = vec![[f64::NAN; 7]; n];
    par_run(P8::inverse_dynamics_batch, args, &mut out).unwrap();
    assert_eq!(bits(&out), bits(&want));
    assert_eq!(
        bits(&map(P8::inverse_dynamics_batch, args).unwrap()),
        bits(&want)
    );

    let want: Vec<_> = s.q.iter().map(Panda::fk_jacobian).collect();
    assert_eq!(
        bits(&map(P4::fk_jacobian_batch, &s.q).unwrap()),
        bits(&want)
    );
    assert_eq!(
        bits(&par_map(P8::fk_jacobian_batch, &s.q).unwrap()),
        bits(&want)
    );

    let want: Vec<_> = s.q.iter().map(Panda::mass_matrix).collect();
    assert_eq!(
        bits(&map(P8::mass_matrix_batch, &s.q).unwrap()),
        bits(&want)
    );
    assert_eq!(
        bits(&par_map(P4::mass_matrix_batch, &s.q).unwrap()),
        bits(&want)
    );

    let want: Vec<_> = (0..n)
        .map(|i| Panda::forward_dynamics(&s.q[i], &s.qd[i], &s.tau[i]))
        .collect();
    let args = (&s.q, &s.qd, &s.tau);
    assert_eq!(
        bits(&par_map(P8::forward_dynamics_batch, args).unwrap()),
        bits(&want)
    );
}

#[test]
fn inputs_of_different_lengths_are_an_error() {
    let s = Samples::<7>::random::<Panda>(20, 6);
    let e = map(P4::inverse_dynamics_batch, (&s.q, &s.qd[..19], &s.qdd)).unwrap_err();
    assert_eq!((e.expected, e.found), (20, 19));
    let mut out = vec![[0.0; 7]; 21];
    assert!(par_run(P8::inverse_dynamics_batch, (&s.q, &s.qd, &s.qdd), &mut out).is_err());
}
