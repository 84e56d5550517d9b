//! A bounded, seeded mutation run over URDF text (the CI-sized sibling of
//! the fuzzer in `fuzz/`): random valid robots from `kinodyn::synthetic`,
//! then one to three mutations each — attributes deleted, parent and child
//! swapped, a joint re-parented, numbers replaced by huge, tiny, NaN,
//! infinite or malformed ones, names replaced by unicode, control characters
//! or nothing, joint types changed, lines deleted, duplicated, swapped,
//! the text truncated — plus very large and very deep robots.
//!
//! Every input must give a typed error with a one-line message, or a valid
//! model; a valid small model must generate every function (or give a typed
//! error) and its interpreter must evaluate; nothing may panic or take long.
//! `KINODYN_MUTATIONS=N` runs `N` cases instead of the default 1500
//! (about a second in release).

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

use kinodyn::Rng;
use kinodyn::synthetic::{SyntheticSpec, random_urdf};
use kinodyn_codegen::functions::{Functions, Kind};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::Model;

/// Largest model sent through generation (a few milliseconds each).
const GENERATE_DOF: usize = 4;

const NUMBERS: &[&str] = &[
    "1e308",
    "-1e308",
    "1e-308",
    "4.9e-324",
    "-0",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e400",
    "0x10",
    "",
    " ",
    "1,2,3",
    "1 2",
    "1 2 3 4",
    "--1",
    "1e",
    ".",
    "١٢٣",
    "99999999999999999999999999999999999999999999999999999999999999999999999",
];

const NAMES: &[&str] = &[
    "",
    " ",
    "ünïcödé",
    "🤖",
    "名前",
    "\u{202e}evil",
    "zero\u{200b}width",
    "a&#10;b",
    "tab&#9;name",
    "cr&#13;",
    "&lt;&amp;&quot;",
    "base",
    "link1",
];

const TYPES: &[&str] = &[
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
    "REVOLUTE",
    "",
];

/// Byte ranges of every attribute value (`="..."`) in `text`.
fn values(text: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut from = 0;
    while let Some(at) = text[from..].find("=\"") {
        let start = from + at + 2;
        let Some(len) = text[start..].find('"') else {
            break;
        };
        out.push((start, start + len));
        from = start + len + 1;
    }
    out
}

/// The attribute names before each value of [`values`].
fn attribute_before(text: &str, value_start: usize) -> &str {
    let head = &text[..value_start - 2];
    let begin = head
        .rfind(|c: char| c.is_whitespace() || c == '<')
        .map_or(0, |i| i + 1);
    &head[begin..]
}

fn replace_range(text: &str, (start, end): (usize, usize), with: &str) -> String {
    format!("{}{}{}", &text[..start], with, &text[end..])
}

/// One random mutation of `text`.
fn mutate(text: &str, rng: &mut Rng) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let vals = values(text);
    let pick = |rng: &mut Rng, n: usize| rng.below(n.max(1));
    match rng.below(11) {
        // Delete one attribute (name and value).
        0 if !vals.is_empty() => {
            let (s, e) = vals[pick(rng, vals.len())];
            let name = attribute_before(text, s);
            replace_range(text, (s - 2 - name.len(), e + 1), "")
        }
        // A number replaced by a troublesome one.
        1 | 2 if !vals.is_empty() => {
            let numeric: Vec<_> = vals
                .iter()
                .copied()
                .filter(|&(s, e)| {
                    text[s..e]
                        .split_whitespace()
                        .all(|t| t.parse::<f64>().is_ok())
                })
                .collect();
            let Some(&(s, e)) = numeric.get(pick(rng, numeric.len())) else {
                return text.to_string();
            };
            let tokens: Vec<&str> = text[s..e].split_whitespace().collect();
            let k = pick(rng, tokens.len());
            let new: Vec<&str> = tokens
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    if i == k {
                        NUMBERS[pick(rng, NUMBERS.len())]
                    } else {
                        t
                    }
                })
                .collect();
            replace_range(text, (s, e), &new.join(" "))
        }
        // A name (link, joint, parent, child, mimic) replaced.
        3 if !vals.is_empty() => {
            let names: Vec<_> = vals
                .iter()
                .copied()
                .filter(|&(s, _)| matches!(attribute_before(text, s), "name" | "link" | "joint"))
                .collect();
            let Some(&range) = names.get(pick(rng, names.len())) else {
                return text.to_string();
            };
            replace_range(text, range, NAMES[pick(rng, NAMES.len())])
        }
        // A joint type replaced.
        4 if !vals.is_empty() => {
            let types: Vec<_> = vals
                .iter()
                .copied()
                .filter(|&(s, _)| attribute_before(text, s) == "type")
                .collect();
            let Some(&range) = types.get(pick(rng, types.len())) else {
                return text.to_string();
            };
            replace_range(text, range, TYPES[pick(rng, TYPES.len())])
        }
        // Parent and child of one joint swapped, or a joint re-parented.
        5 | 6 => {
            let parents: Vec<_> = vals
                .iter()
                .copied()
                .filter(|&(s, _)| text[..s].ends_with("<parent link=\""))
                .collect();
            let children: Vec<_> = vals
                .iter()
                .copied()
                .filter(|&(s, _)| text[..s].ends_with("<child link=\""))
                .collect();
            if parents.is_empty() || children.is_empty() {
                return text.to_string();
            }
            let p = parents[pick(rng, parents.len())];
            let c = if rng.chance(0.5) {
                // The child right after this parent (same joint).
                children
                    .iter()
                    .copied()
                    .find(|c| c.0 > p.0)
                    .unwrap_or(children[0])
            } else {
                children[pick(rng, children.len())]
            };
            let (pv, cv) = (text[p.0..p.1].to_string(), text[c.0..c.1].to_string());
            let (first, second) = if p.0 < c.0 {
                ((p, &cv), (c, &pv))
            } else {
                ((c, &pv), (p, &cv))
            };
            let once = replace_range(text, second.0, second.1);
            replace_range(&once, first.0, first.1)
        }
        7 if lines.len() > 1 => {
            let k = pick(rng, lines.len());
            let mut l = lines.clone();
            l.remove(k);
            l.join("\n")
        }
        8 if !lines.is_empty() => {
            let k = pick(rng, lines.len());
            let mut l = lines.clone();
            l.insert(k, lines[k]);
            l.join("\n")
        }
        9 if lines.len() > 1 => {
            let mut l = lines.clone();
            let (a, b) = (pick(rng, l.len()), pick(rng, l.len()));
            l.swap(a, b);
            l.join("\n")
        }
        _ => {
            let mut end = pick(rng, text.len());
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            text[..end].to_string()
        }
    }
}

/// Runs one input through the pipeline; returns whether it gave a model.
fn exercise(text: &str) -> bool {
    let model = match Model::from_urdf_str(text, "mutated.urdf") {
        Ok(model) => model,
        Err(e) => {
            let message = e.to_string();
            assert!(
                !message.contains(['\n', '\r']),
                "multi-line message: {message:?}"
            );
            assert!(message.starts_with("mutated.urdf"), "{message}");
            return false;
        }
    };
    for frame in &model.frames {
        model.frame_index(&frame.name).expect("own frame found");
    }
    if model.dof() > GENERATE_DOF {
        return true;
    }
    let ee = model.frames[model.frames.len() - 1].name.clone();
    let functions = Functions::build(&model, &ee, &Kind::ALL).expect("a valid model builds");
    let n = model.dof();
    for f in &functions.functions {
        let v = vec![0.3; n];
        let args: Vec<&[f64]> = f.args.iter().map(|_| v.as_slice()).collect();
        assert_eq!(functions.eval(f, &args).len(), f.outputs.len());
    }
    let code = generate(
        &model,
        &RobotSpec::new("Mutated", &ee),
        &UrdfEmbed::Inline(text.to_string()),
    )
    .expect("a valid model generates");
    assert!(code.to_file().contains("pub struct Mutated;"));
    true
}

/// Runs `exercise`, turning a panic or a slow case into a failure that shows the input.
fn check_case(label: &str, text: &str, limit: Duration) -> bool {
    let start = Instant::now();
    let result = catch_unwind(AssertUnwindSafe(|| exercise(text)));
    let elapsed = start.elapsed();
    match result {
        Ok(valid) => {
            assert!(elapsed < limit, "{label}: took {elapsed:?}; input:\n{text}");
            valid
        }
        Err(_) => panic!("{label}: panicked; input:\n{text}"),
    }
}

fn spec(rng: &mut Rng) -> SyntheticSpec {
    let joints = 1 + rng.below(5);
    SyntheticSpec {
        joints,
        branching: rng.uniform(0.0, 0.6),
        prismatic: rng.uniform(0.0, 0.4),
        continuous: rng.uniform(0.0, 0.4),
        fixed: rng.uniform(0.0, 0.5),
        mimic: rng.uniform(0.0, 0.4),
        massless: rng.uniform(0.0, 0.5),
        limitless: rng.uniform(0.0, 0.5),
        ee_chain: rng.chance(0.7),
        quirks: rng.chance(0.5),
    }
}

#[test]
fn mutated_urdfs_never_panic() {
    let cases: usize = std::env::var("KINODYN_MUTATIONS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(1500);
    let mut rng = Rng::new(0x6d75_7461_7465);
    let (mut valid, mut invalid) = (0, 0);
    for case in 0..cases {
        let spec = spec(&mut rng);
        let mut text = random_urdf(&mut rng, &spec);
        for _ in 0..1 + rng.below(3) {
            text = mutate(&text, &mut rng);
        }
        if check_case(&format!("case {case}"), &text, Duration::from_secs(10)) {
            valid += 1;
        } else {
            invalid += 1;
        }
    }
    println!("{cases} mutated URDFs: {valid} valid models, {invalid} typed errors");
    // Both outcomes must be common, or the mutations are not doing their job.
    assert!(
        valid > cases / 10 && invalid > cases / 10,
        "{valid} / {invalid}"
    );
}

#[test]
fn control_characters_in_names_give_one_line_messages() {
    for name in ["a&#10;b", "a&#13;&#10;b", "x&#9;y", "del&#127;"] {
        let text =
            format!("<robot name=\"r\"><link name=\"{name}\"/><link name=\"{name}\"/></robot>");
        let e = Model::from_urdf_str(&text, "names.urdf")
            .unwrap_err()
            .to_string();
        assert!(!e.contains(['\n', '\r', '\t', '\u{7f}']), "{e:?}");
        assert!(e.contains("is used twice"), "{e}");
    }
    let e = Model::from_urdf_str(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" type=\"revolute&#10;\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>",
        "type.urdf",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("joint type \"revolute\\n\""), "{e}");
}

/// Thousands of links, deep chains: linear-time parsing, no recursion.
#[test]
fn large_and_deep_robots() {
    let mut rng = Rng::new(5);
    for (label, spec) in [
        (
            "tree of 3000 joints",
            SyntheticSpec {
                mimic: 0.1,
                ..SyntheticSpec::tree(3000)
            },
        ),
        ("chain of 20000 joints", SyntheticSpec::chain(20_000)),
    ] {
        let text = random_urdf(&mut rng, &spec);
        let start = Instant::now();
        let model = Model::from_urdf_str(&text, "big.urdf").expect("valid");
        assert!(model.frames.len() > 3000, "{label}");
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "{label}: {:?}",
            start.elapsed()
        );
        // And the same text mutated: still an error or a model, quickly.
        for _ in 0..5 {
            let mutated = mutate(&text, &mut rng);
            let start = Instant::now();
            let _ = Model::from_urdf_str(&mutated, "big.urdf").map_err(|e| e.to_string());
            assert!(start.elapsed() < Duration::from_secs(10), "{label} mutated");
        }
    }
    // Forward kinematics of a 300-joint chain generates quickly.
    let model = Model::from_urdf_str(
        &random_urdf(&mut rng, &SyntheticSpec::chain(300)),
        "deep.urdf",
    )
    .unwrap();
    let start = Instant::now();
    let f = Functions::build(&model, kinodyn::synthetic::EE_LINK, &[Kind::Fk]).unwrap();
    assert_eq!(f.functions.len(), 1);
    assert!(start.elapsed() < Duration::from_secs(10));
}
