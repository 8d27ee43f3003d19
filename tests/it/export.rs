//! `--export FILE.svg` as users meet it: the real binary writes a figure that an XML parser
//! reads series by series and a real SVG renderer (resvg) turns into a non-blank image; bad
//! paths fail before any work with one line and exit 2, leaving no file behind.
//!
//! `SCORELIFE_PREVIEW=/tmp/fig.png cargo test --test it export::preview` also writes a PNG
//! of the figure to look at.

use crate::common::{bin_with_timeout as bin, fontdb, light};
use resvg::{tiny_skia, usvg};
use scorelife::present::theme::Theme;
use std::path::{Path, PathBuf};

/// Small settings so each run takes a moment.
const QUICK: [&str; 6] = ["--order", "6", "--samples", "80", "--seed", "3"];

/// Runs an export that must succeed; returns the SVG text.
fn export(dir: &Path, name: &str, args: &[&str]) -> String {
    let path = dir.join(name);
    let out = bin()
        .args(args)
        .arg("--export")
        .arg(&path)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "export failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty(), "export printed to stdout");
    std::fs::read_to_string(&path).expect("svg written")
}

/// Runs an export that must fail: exit 2, one `error: --FLAG ...` line on stderr.
fn export_fails(path: &Path, args: &[&str], flag: &str) -> String {
    let out = bin()
        .args(args)
        .arg("--export")
        .arg(path)
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2), "status for {}", path.display());
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(stderr.lines().count(), 1, "one line: {stderr:?}");
    assert!(
        stderr.starts_with(&format!("error: --{flag} ")),
        "names --{flag}: {stderr:?}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// Every `<text>` of the document.
fn texts(doc: &roxmltree::Document) -> Vec<String> {
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or_default().trim().to_string())
        .collect()
}

fn attr_is(node: &roxmltree::Node, name: &str, color: &str) -> bool {
    node.attribute(name)
        .is_some_and(|v| v.eq_ignore_ascii_case(color))
}

/// Polylines stroked in a colour, with their number of points.
fn polylines(doc: &roxmltree::Document, color: &str) -> Vec<usize> {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline") && attr_is(n, "stroke", color))
        .map(|n| {
            n.attribute("points")
                .unwrap_or_default()
                .split_whitespace()
                .count()
        })
        .collect()
}

fn filled(doc: &roxmltree::Document, tag: &str, color: &str) -> usize {
    doc.descendants()
        .filter(|n| n.has_tag_name(tag) && attr_is(n, "fill", color))
        .count()
}

/// The document positions of the hollow circles stroked in a colour.
fn rings(doc: &roxmltree::Document, color: &str) -> Vec<usize> {
    doc.descendants()
        .enumerate()
        .filter(|(_, n)| {
            n.has_tag_name("circle") && attr_is(n, "stroke", color) && attr_is(n, "fill", "none")
        })
        .map(|(i, _)| i)
        .collect()
}

/// The SVG rendered by resvg.
fn render(svg: &str) -> tiny_skia::Pixmap {
    let options = usvg::Options {
        fontdb: std::sync::Arc::new(fontdb()),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).expect("usvg parses the export");
    let size = tree.size().to_int_size();
    let mut pixmap = tiny_skia::Pixmap::new(size.width(), size.height()).expect("pixmap");
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap
}

#[test]
fn figure_has_every_series_legend_and_the_parameters_in_its_title() {
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = export(
        dir.path(),
        "fig.svg",
        &[&QUICK[..], &["--steps", "4"]].concat(),
    );
    let doc = roxmltree::Document::parse(&svg).expect("valid XML");
    let root = doc.root_element();
    assert!(root.has_tag_name("svg"));
    assert_eq!(root.attribute("width"), Some("1200"));
    assert_eq!(root.attribute("height"), Some("900"));

    let texts = texts(&doc);
    let has = |want: &str| texts.iter().any(|t| t.contains(want));
    for want in [
        "Faber–Schauder",
        "poly deg 2",
        "samples",
        "node min",
        "poly min",
        "best sample",
        "x",
        "θ",
        "±2.4",
        "±12°",
        "S(l, x)",
        "step",
        "cart-pole",
    ] {
        assert!(has(want), "no text {want:?} in {texts:?}");
    }
    // the title names the state's history and every parameter
    assert!(has("after 4 steps"), "{texts:?}");
    // (the parameter lines wrap to the figure's width)
    let params = texts.join("  ·  ");
    for want in [
        "preset approx-paper",
        "cost alive",
        "γ = 0.8",
        "horizon 200",
        "order 6",
        "degree 2",
        "samples 80",
        "controller approx",
        "seed 3",
    ] {
        assert!(params.contains(want), "{want:?} not in {params:?}");
    }

    // each series in its theme colour, with all of its points
    let theme = light();
    let faber = polylines(&doc, &hex(theme.faber.rgb()));
    assert!(
        faber.contains(&65),
        "Faber–Schauder line through 2^6 + 1 nodes: {faber:?}"
    );
    let poly = polylines(&doc, &hex(theme.poly.rgb()));
    assert!(
        poly.contains(&201),
        "polynomial drawn at 201 points: {poly:?}"
    );
    // the samples are rings (hollow, so the line over them stays visible), drawn before
    // the line they lie on
    let samples = rings(&doc, &hex(theme.samples.rgb()));
    assert!(
        samples.len() >= 80,
        "80 Monte-Carlo samples, got {} rings",
        samples.len()
    );
    let line = doc
        .descendants()
        .position(|n| {
            n.has_tag_name("polyline")
                && attr_is(&n, "stroke", &hex(theme.faber.rgb()))
                && n.attribute("points")
                    .unwrap_or_default()
                    .split_whitespace()
                    .count()
                    == 65
        })
        .expect("the Faber–Schauder line");
    assert!(samples.iter().all(|&i| i < line), "samples under the line");
    assert!(
        filled(&doc, "circle", &hex(theme.exact_min.rgb())) >= 1,
        "exact min marker"
    );
    assert!(
        filled(&doc, "polygon", &hex(theme.poly_min.rgb())) >= 1,
        "poly min marker"
    );
    // trajectory: the initial state and 4 steps
    let x = polylines(&doc, &hex(theme.position.rgb()));
    assert!(x.contains(&5), "x over 5 states: {x:?}");
    let theta = polylines(&doc, &hex(theme.angle.rgb()));
    assert!(theta.contains(&5), "θ over 5 states: {theta:?}");
    // the cart-pole: cart body and pole
    assert!(filled(&doc, "rect", &hex(theme.cart.rgb())) >= 1, "cart");
    assert!(!polylines(&doc, &hex(theme.pole.rgb())).is_empty(), "pole");

    for bad in ["NaN", "inf"] {
        assert!(!svg.contains(bad), "{bad} in the file");
    }
}

#[test]
fn non_finite_values_never_reach_the_file() {
    // weights this large make every S(l, x) infinite
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = export(
        dir.path(),
        "inf.svg",
        &[
            "--cost",
            "quadratic",
            "--q",
            "1e308,1e308,1e308,1e308",
            "--order",
            "4",
        ],
    );
    let doc = roxmltree::Document::parse(&svg).expect("valid XML");
    for bad in ["NaN", "inf"] {
        assert!(
            !svg.to_lowercase().contains(&bad.to_lowercase()),
            "{bad} in the file"
        );
    }
    // the series are still named, and said to be missing
    let texts = texts(&doc);
    assert!(
        texts.iter().any(|t| t == "Faber–Schauder (not shown)"),
        "{texts:?}"
    );
    render(&svg);
}

#[test]
fn figure_renders_to_a_non_blank_image() {
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = export(
        dir.path(),
        "fig.svg",
        &[&QUICK[..], &["--steps", "2"]].concat(),
    );
    let pixmap = render(&svg);
    assert_eq!((pixmap.width(), pixmap.height()), (1200, 900));
    let (r, g, b) = light().background.rgb();
    let pixels: Vec<[u8; 4]> = pixmap
        .pixels()
        .iter()
        .map(|p| [p.red(), p.green(), p.blue(), p.alpha()])
        .collect();
    let drawn = pixels.iter().filter(|p| **p != [r, g, b, 255]).count();
    let distinct: std::collections::HashSet<[u8; 4]> = pixels.iter().copied().collect();
    assert!(
        drawn > pixels.len() / 50,
        "only {drawn} of {} pixels drawn",
        pixels.len()
    );
    assert!(distinct.len() > 50, "only {} colours", distinct.len());
}

#[test]
fn themes_apply_and_light_is_the_default() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (name, args) in [
        ("light", None),
        ("default", Some("default")),
        ("ansi", Some("ansi")),
    ] {
        let mut all = QUICK.to_vec();
        if let Some(theme) = args {
            all.extend(["--theme", theme]);
        }
        let svg = export(dir.path(), &format!("{name}.svg"), &all);
        let theme = Theme::builtin(name).expect("theme");
        let doc = roxmltree::Document::parse(&svg).expect("xml");
        let background = hex(theme.background.rgb());
        assert!(
            filled(&doc, "rect", &background) >= 1,
            "{name}: background {background}"
        );
        assert!(
            !polylines(&doc, &hex(theme.faber.rgb())).is_empty(),
            "{name}: Faber–Schauder in its colour"
        );
    }
}

#[test]
fn width_and_height_set_the_size_and_are_checked() {
    let dir = tempfile::tempdir().expect("tempdir");
    let svg = export(
        dir.path(),
        "small.svg",
        &[&QUICK[..], &["--width", "640", "--height", "480"]].concat(),
    );
    let doc = roxmltree::Document::parse(&svg).expect("xml");
    assert_eq!(doc.root_element().attribute("width"), Some("640"));
    assert_eq!(doc.root_element().attribute("height"), Some("480"));
    // the smallest size still draws
    let tiny = export(
        dir.path(),
        "tiny.svg",
        &[&QUICK[..], &["--width", "100", "--height", "100"]].concat(),
    );
    roxmltree::Document::parse(&tiny).expect("xml");

    for (flag, value) in [
        ("width", "99"),
        ("width", "10001"),
        ("height", "0"),
        ("height", "tall"),
    ] {
        let path = dir.path().join("bad.svg");
        let stderr = export_fails(&path, &[&format!("--{flag}"), value], flag);
        assert!(stderr.contains("100..=10000"), "{stderr}");
        assert!(!path.exists());
    }
}

#[test]
fn bad_paths_fail_at_once_with_one_line_and_leave_nothing() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("plain-file");
    std::fs::write(&file, "not a folder").expect("write");
    let folder = dir.path().join("folder.svg");
    std::fs::create_dir(&folder).expect("mkdir");
    let cases: [(PathBuf, &str); 5] = [
        (dir.path().join("fig.png"), ".svg"),
        (dir.path().join("fig"), ".svg"),
        (folder.clone(), "directory"),
        (dir.path().join("missing").join("fig.svg"), "does not exist"),
        (file.join("fig.svg"), "not a folder"),
    ];
    for (path, why) in cases {
        // a heavy computation: the error has to come before it
        let stderr = export_fails(&path, &["--order", "22"], "export");
        assert!(stderr.contains(why), "{}: {stderr}", path.display());
        assert!(stderr.contains(&path.display().to_string()), "{stderr}");
    }
    assert_eq!(entries(dir.path()), ["folder.svg", "plain-file"]);
    assert!(entries(&folder).is_empty());
}

#[test]
fn an_unwritable_folder_fails_before_the_computation() {
    // the tests may run as root, which writes anywhere a file system allows: /proc allows
    // no new files to anyone
    let path = Path::new("/proc/scorelife-fig.svg");
    let stderr = export_fails(path, &["--order", "22"], "export");
    assert!(stderr.contains("cannot write"), "{stderr}");
    assert!(!path.exists());
}

#[test]
fn a_failed_export_never_clobbers_a_good_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    let good = dir.path().join("good.svg");
    std::fs::write(&good, "<svg>good</svg>").expect("write");
    let theme = dir.path().join("broken.toml");
    std::fs::write(&theme, "name = 3\n").expect("write");
    for (args, flag) in [
        (vec!["--gamma", "2"], "gamma"),
        (vec!["--theme", "no-such-theme"], "theme"),
        (vec!["--width", "5"], "width"),
    ] {
        let stderr = export_fails(&good, &args, flag);
        assert!(!stderr.is_empty());
        assert_eq!(
            std::fs::read_to_string(&good).expect("read"),
            "<svg>good</svg>"
        );
    }
    // a broken theme file: an error naming the file, nothing written
    let out = bin()
        .args(["--theme"])
        .arg(&theme)
        .arg("--export")
        .arg(&good)
        .output()
        .expect("run");
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(&good).expect("read"),
        "<svg>good</svg>"
    );
    assert_eq!(entries(dir.path()), ["broken.toml", "good.svg"]);

    // a successful export replaces it whole, through no leftover temporary file
    let svg = export(dir.path(), "good.svg", &QUICK);
    assert!(svg.starts_with("<svg"), "{}", &svg[..40.min(svg.len())]);
    roxmltree::Document::parse(&svg).expect("xml");
    assert_eq!(entries(dir.path()), ["broken.toml", "good.svg"]);
}

#[test]
fn export_and_json_together_share_one_computation() {
    let dir = tempfile::tempdir().expect("tempdir");
    let json = dir.path().join("data.json");
    let svg = export(
        dir.path(),
        "fig.svg",
        &[&QUICK[..], &["--json", json.to_str().expect("utf-8")]].concat(),
    );
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    // the figure's node-minimum legend shows the JSON's exact_min value
    let value = data["exact_min"]["value"].as_f64().expect("value");
    let doc = roxmltree::Document::parse(&svg).expect("xml");
    let legend = texts(&doc)
        .into_iter()
        .find(|t| t.starts_with("node min"))
        .expect("node min legend");
    let shown: f64 = legend
        .split("S = ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect("a value in the legend");
    assert!(
        (shown - value).abs() <= 1e-3 * value.abs().max(1.0),
        "{legend} vs {value}"
    );
}

/// Writes a PNG of a default-size export to `$SCORELIFE_PREVIEW` (for looking at it).
#[test]
fn preview() {
    let Some(target) = std::env::var_os("SCORELIFE_PREVIEW") else {
        return;
    };
    let dir = tempfile::tempdir().expect("tempdir");
    let extra: Vec<String> = std::env::var("SCORELIFE_PREVIEW_ARGS")
        .unwrap_or_else(|_| "--steps 30".into())
        .split_whitespace()
        .map(String::from)
        .collect();
    let extra: Vec<&str> = extra.iter().map(String::as_str).collect();
    let svg = export(dir.path(), "fig.svg", &extra);
    std::fs::write(Path::new(&target).with_extension("svg"), &svg).expect("write svg");
    render(&svg).save_png(&target).expect("write png");
}

/// The default figure and a paper's figure for the paper's four forces: valid SVG that names
/// the action set, with and without --json beside it.
#[test]
fn m_ary_action_sets_export() {
    let dir = tempfile::tempdir().unwrap();
    let four = [
        "--actions",
        "-10,-5,5,10",
        "--samples",
        "40",
        "--steps",
        "4",
    ];
    let svg = export(dir.path(), "four.svg", &four);
    let doc = roxmltree::Document::parse(&svg).expect("valid SVG");
    let all = texts(&doc).join("\n");
    assert!(all.contains("forces -10,-5,5,10 N"), "{all}");
    assert!(all.contains("order 5"), "{all}");
    let svg = export(
        dir.path(),
        "origin.svg",
        &[
            "--figure",
            "origin",
            "--actions",
            "-10,0,10",
            "--order",
            "4",
        ],
    );
    let doc = roxmltree::Document::parse(&svg).expect("valid SVG");
    let all = texts(&doc).join("\n");
    assert!(all.contains("f(x, 1) (push 0 N)"), "{all}");
}
