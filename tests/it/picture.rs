//! The README's picture of the explorer (docs/explorer.svg) is what the key script next to it
//! gives today, and a well-formed SVG a renderer can draw.

use crate::common::bin;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const MAKE: &str = "scorelife-tui --steps 20 --script docs/explorer.keys --snapshot docs/explorer.svg --size 132x40";

#[test]
fn the_readme_picture_is_current() {
    let keys = std::fs::read_to_string(format!("{ROOT}/docs/explorer.keys")).unwrap();
    assert!(
        keys.contains(MAKE),
        "docs/explorer.keys names the command that makes the picture"
    );
    let dir = tempfile::tempdir().unwrap();
    let made = dir.path().join("explorer.svg");
    let mut args: Vec<String> = MAKE.split(' ').skip(1).map(String::from).collect();
    args[3] = format!("{ROOT}/docs/explorer.keys");
    args[5] = made.display().to_string();
    bin().args(&args).assert().success();
    let made = std::fs::read_to_string(made).unwrap();
    let committed = std::fs::read_to_string(format!("{ROOT}/docs/explorer.svg")).unwrap();
    assert!(
        made == committed,
        "docs/explorer.svg is out of date (the screen changed): run `cargo run --release -- {}` and commit it",
        MAKE.trim_start_matches("scorelife-tui ")
    );
}

#[test]
fn the_picture_is_a_drawable_svg_of_the_whole_screen() {
    let text = std::fs::read_to_string(format!("{ROOT}/docs/explorer.svg")).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("width"), Some("1188"));
    assert_eq!(root.attribute("height"), Some("720"));
    let words: String = root
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .collect();
    for shown in [
        "Score-life",
        "parameters",
        "approx-paper",
        "cart-pole",
        "22/500",
    ] {
        assert!(words.contains(shown), "{shown} is in the picture");
    }
    let tree = resvg::usvg::Tree::from_str(&text, &resvg::usvg::Options::default()).unwrap();
    assert_eq!(tree.size().width(), 1188.0);
}
