//! Generated code is a function of the model alone: byte-identical across
//! runs, across processes (each with its own `HashMap` seeds) and across
//! rewritings of the URDF that do not change the model.
//!
//! - **Runs**: the same robot generated twice in one process.
//! - **Processes and hash seeds**: this test binary re-runs itself
//!   (`child_generates`, a no-op unless `KINODYN_DETERMINISM_CHILD` names an
//!   output file) in fresh processes. `std`'s `RandomState` draws its keys
//!   from the OS per process, so every child iterates its hash maps in a
//!   different order; the children's files must equal the parent's.
//! - **Element order**: [`rewrite`] re-serialises the document with links
//!   shuffled, joints moved among the links (each link's child joints keep
//!   their relative order, so the depth-first joint order is unchanged),
//!   attributes reversed, other indentation, runs of whitespace inside number
//!   lists, comments and unknown elements between the records. The emitted
//!   file must be byte-identical except the source hash in the header
//!   (the hash of the text, different by design), which is masked.

use std::process::Command;

use kinodyn::Rng;
use kinodyn::synthetic::{EE_LINK, SyntheticSpec, random_urdf};
use kinodyn_codegen::robot::{RobotSpec, UrdfEmbed, generate};
use kinodyn_model::Model;

/// `(name, URDF text, end effector)` of the robots compared.
fn robots() -> Vec<(&'static str, String, &'static str)> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let read = |p: &str| std::fs::read_to_string(format!("{root}/{p}")).expect("bundled robot");
    let mimic = SyntheticSpec {
        mimic: 0.3,
        fixed: 0.4,
        ..SyntheticSpec::tree(7)
    };
    vec![
        ("ur5", read("robots/ur5.urdf"), "tool0"),
        (
            "panda_fingers",
            read("robots/panda_fingers.urdf"),
            "panda_rightfinger",
        ),
        (
            "tree_mimic",
            random_urdf(&mut Rng::new(11), &mimic),
            EE_LINK,
        ),
    ]
}

/// The generated file, with the source hash masked.
fn generated(text: &str, ee: &str) -> String {
    let model = Model::from_urdf_str(text, "robot.urdf").expect("valid robot");
    let code = generate(
        &model,
        &RobotSpec::new("Robot", ee),
        // The embedded text is the input itself; the code is what must not vary.
        &UrdfEmbed::Inline(String::new()),
    )
    .expect("generates");
    mask_hash(&code.to_file())
}

fn mask_hash(file: &str) -> String {
    let marker = "(fnv1a64 ";
    match file.find(marker) {
        Some(at) => {
            let start = at + marker.len();
            format!(
                "{}{}{}",
                &file[..start],
                "0".repeat(16),
                &file[start + 16..]
            )
        }
        None => file.to_string(),
    }
}

#[test]
fn repeated_generation_is_identical() {
    for (name, text, ee) in robots() {
        assert!(
            generated(&text, ee) == generated(&text, ee),
            "{name}: two generations differ"
        );
    }
}

/// The child half of [`separate_processes_agree`].
#[test]
fn child_generates() {
    let Ok(out) = std::env::var("KINODYN_DETERMINISM_CHILD") else {
        return;
    };
    let mut all = String::new();
    for (name, text, ee) in robots() {
        all.push_str(&format!("==== {name}\n"));
        all.push_str(&generated(&text, ee));
    }
    std::fs::write(out, all).expect("the output file is writable");
}

#[test]
fn separate_processes_agree() {
    let mut expected = String::new();
    for (name, text, ee) in robots() {
        expected.push_str(&format!("==== {name}\n"));
        expected.push_str(&generated(&text, ee));
    }
    let exe = std::env::current_exe().expect("the test binary");
    let dir = std::env::temp_dir();
    for k in 0..3 {
        let out = dir.join(format!("kinodyn-determinism-{}-{k}.rs", std::process::id()));
        let child = Command::new(&exe)
            .args(["--exact", "child_generates", "--test-threads", "1"])
            .env("KINODYN_DETERMINISM_CHILD", &out)
            .output()
            .expect("the test binary runs");
        assert!(
            child.status.success(),
            "child {k} failed: {}",
            String::from_utf8_lossy(&child.stderr)
        );
        let got = std::fs::read_to_string(&out).expect("the child wrote its file");
        let _ = std::fs::remove_file(&out);
        if got != expected {
            let line = got
                .lines()
                .zip(expected.lines())
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            panic!("process {k} generated different code (first difference at line {line})");
        }
    }
}

#[test]
fn element_order_does_not_matter() {
    for (name, text, ee) in robots() {
        let expected = generated(&text, ee);
        let model = Model::from_urdf_str(&text, "robot.urdf").unwrap();
        for seed in 0..4 {
            let variant = rewrite(&text, &mut Rng::new(seed));
            assert_ne!(variant, text);
            let again = Model::from_urdf_str(&variant, "robot.urdf")
                .unwrap_or_else(|e| panic!("{name} seed {seed}: rewrite broke the URDF: {e}"));
            assert_eq!(again.dof_names(), model.dof_names(), "{name} seed {seed}");
            let got = generated(&variant, ee);
            assert!(
                got == expected,
                "{name} seed {seed}: generated code depends on the element order"
            );
        }
    }
}

/// The rewriting itself is checked not to be the identity on what it claims to move.
#[test]
fn rewrite_moves_links_and_joints() {
    let text = &robots()[0].1;
    let original = roxmltree::Document::parse(text).unwrap();
    let variant = rewrite(text, &mut Rng::new(3));
    let rewritten = roxmltree::Document::parse(&variant).unwrap();
    let order = |d: &roxmltree::Document| -> Vec<String> {
        d.root_element()
            .children()
            .filter(|n| n.is_element())
            .filter_map(|n| n.attribute("name").map(str::to_string))
            .collect()
    };
    let (a, b) = (order(&original), order(&rewritten));
    assert_ne!(a, b, "element order unchanged");
    let (mut a, mut b) = (a, b);
    a.sort();
    b.sort();
    assert_eq!(a, b, "elements lost");
}

/// A model-preserving rewriting of a URDF document (see the module doc).
fn rewrite(text: &str, rng: &mut Rng) -> String {
    let doc = roxmltree::Document::parse(text).expect("valid XML");
    let root = doc.root_element();
    let elements: Vec<roxmltree::Node> = root.children().filter(|n| n.is_element()).collect();
    let is = |n: &roxmltree::Node, tag: &str| n.tag_name().name() == tag;
    let mut links: Vec<roxmltree::Node> =
        elements.iter().copied().filter(|n| is(n, "link")).collect();
    let others: Vec<roxmltree::Node> = elements
        .iter()
        .copied()
        .filter(|n| !is(n, "link") && !is(n, "joint"))
        .collect();
    shuffle(&mut links, rng);
    // Joints: queues per parent link in document order; the output takes the
    // head of a random non-empty queue each time.
    let mut queues: Vec<(String, Vec<roxmltree::Node>)> = Vec::new();
    for j in elements.iter().copied().filter(|n| is(n, "joint")) {
        let parent = j
            .children()
            .find(|c| c.is_element() && is(c, "parent"))
            .and_then(|p| p.attribute("link"))
            .unwrap_or("")
            .to_string();
        match queues.iter_mut().find(|(p, _)| *p == parent) {
            Some((_, q)) => q.push(j),
            None => queues.push((parent, vec![j])),
        }
    }
    for (_, q) in &mut queues {
        q.reverse();
    }
    let mut joints = Vec::new();
    while queues.iter().any(|(_, q)| !q.is_empty()) {
        let open: Vec<usize> = (0..queues.len())
            .filter(|&i| !queues[i].1.is_empty())
            .collect();
        let pick = open[rng.below(open.len())];
        joints.push(queues[pick].1.pop().expect("non-empty"));
    }
    // Interleave links, joints and the rest at random, each list in its new order.
    let mut lists = [links, joints, others];
    for list in &mut lists {
        list.reverse();
    }
    let mut order = Vec::new();
    while lists.iter().any(|l| !l.is_empty()) {
        let open: Vec<usize> = (0..3).filter(|&i| !lists[i].is_empty()).collect();
        let pick = open[rng.below(open.len())];
        order.push(lists[pick].pop().expect("non-empty"));
    }
    let mut out = String::from("<?xml version=\"1.0\"?>\n<!-- rewritten -->\n");
    out.push_str("<robot");
    write_attributes(&mut out, root, rng);
    out.push_str(">\n");
    for node in order {
        if rng.chance(0.3) {
            out.push_str("  <!-- a comment <link name=\"not_a_link\"/> -->\n");
        }
        if rng.chance(0.2) {
            out.push_str("  <gazebo reference=\"x\"><material>Gazebo/Grey</material></gazebo>\n");
        }
        write_element(&mut out, node, 1, rng);
    }
    out.push_str("</robot>\n");
    out
}

fn write_element(out: &mut String, node: roxmltree::Node, depth: usize, rng: &mut Rng) {
    let indent = if rng.chance(0.5) { "\t" } else { "   " }.repeat(depth);
    out.push_str(&indent);
    out.push('<');
    out.push_str(node.tag_name().name());
    write_attributes(out, node, rng);
    let children: Vec<roxmltree::Node> = node.children().filter(|n| n.is_element()).collect();
    if children.is_empty() {
        out.push_str(if rng.chance(0.5) { "/>\n" } else { "></_x>\n" });
        if out.ends_with("></_x>\n") {
            out.truncate(out.len() - "></_x>\n".len());
            out.push_str(&format!("></{}>\n", node.tag_name().name()));
        }
        return;
    }
    out.push_str(">\n");
    for child in children {
        write_element(out, child, depth + 1, rng);
    }
    out.push_str(&indent);
    out.push_str(&format!("</{}>\n", node.tag_name().name()));
}

/// Attributes in reverse order, number lists re-spaced, values escaped.
fn write_attributes(out: &mut String, node: roxmltree::Node, rng: &mut Rng) {
    let attributes: Vec<roxmltree::Attribute> = node.attributes().collect();
    for a in attributes.iter().rev() {
        let value = a.value();
        let numeric =
            !value.is_empty() && value.split_whitespace().all(|t| t.parse::<f64>().is_ok());
        let value = if numeric {
            let sep = if rng.chance(0.5) { " \t " } else { "\n   " };
            let tokens: Vec<&str> = value.split_whitespace().collect();
            format!(" {} ", tokens.join(sep))
        } else {
            value.to_string()
        };
        let escaped = value
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('"', "&quot;")
            .replace('\n', "&#10;")
            .replace('\t', "&#9;");
        out.push_str(&format!(
            "{}{}=\"{}\"",
            if rng.chance(0.5) { " " } else { "\n  " },
            a.name(),
            escaped
        ));
    }
}

fn shuffle<T>(items: &mut [T], rng: &mut Rng) {
    for i in (1..items.len()).rev() {
        items.swap(i, rng.below(i + 1));
    }
}
