//! The synthetic robots under `fixtures/synthetic/` (and `fixtures/looped/`) are exactly what
//! `kinodyn::synthetic::random_urdf` makes for their seeds, so the compiled
//! check in `generated.rs` covers the generator's current output.
//! `KINODYN_BLESS=1 cargo test -p kinodyn-tests --test synthetic_fixtures` rewrites them.

use kinodyn::Rng;
use kinodyn::synthetic::{SyntheticSpec, random_urdf};

/// `(path under fixtures/ without `.urdf`, seed, spec)` of every synthetic fixture: chains and trees of
/// 1–12 moving joints with random axes, rpy origins, inertias, prismatic,
/// continuous and fixed joints; some with mimic joints.
fn table() -> Vec<(String, u64, SyntheticSpec)> {
    let mut out = Vec::new();
    for n in 1..=12usize {
        let massive = |s: SyntheticSpec| SyntheticSpec { massless: 0.0, ..s };
        out.push((
            format!("synthetic/chain{n:02}"),
            100 + n as u64,
            massive(SyntheticSpec::chain(n)),
        ));
        out.push((
            format!("synthetic/tree{n:02}"),
            200 + n as u64,
            massive(SyntheticSpec::tree(n)),
        ));
    }
    for (n, seed) in [(4usize, 301u64), (7, 302), (10, 303)] {
        let spec = SyntheticSpec {
            mimic: 0.25,
            massless: 0.0,
            ..SyntheticSpec::tree(n)
        };
        out.push((format!("synthetic/mimic{n:02}"), seed, spec));
    }
    // The looped emission's robots (issue #13): a 60-joint chain and a
    // 120-joint tree with mimic joints.
    out.push((
        "looped/chain60".to_string(),
        460,
        SyntheticSpec {
            massless: 0.0,
            ..SyntheticSpec::chain(60)
        },
    ));
    out.push((
        "looped/tree120".to_string(),
        520,
        SyntheticSpec {
            massless: 0.0,
            mimic: 0.1,
            ..SyntheticSpec::tree(120)
        },
    ));
    out
}

#[test]
fn synthetic_fixtures_are_current() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures");
    let bless = std::env::var_os("KINODYN_BLESS").is_some();
    let mut stale = Vec::new();
    for (stem, seed, spec) in table() {
        let text = random_urdf(&mut Rng::new(seed), &spec);
        let path = dir.join(format!("{stem}.urdf"));
        if bless {
            std::fs::write(&path, &text).unwrap();
        } else if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
            stale.push(stem);
        }
    }
    assert!(
        stale.is_empty(),
        "stale synthetic fixtures {stale:?}: rerun with KINODYN_BLESS=1"
    );
}
