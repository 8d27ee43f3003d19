//! The README's picture of the explorer (docs/explorer.svg) is what the key script next to it
//! gives today, and a well-formed SVG a renderer can draw.

use crate::common::{bin, present};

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

/// The picture's text elements: (first x, characters, bold) in document order.
fn text_elements(text: &str) -> Vec<(f64, String)> {
    let doc = roxmltree::Document::parse(text).unwrap();
    doc.root_element()
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| {
            let x = n
                .attribute("x")
                .and_then(|xs| xs.split(' ').next())
                .and_then(|x| x.parse().ok())
                .expect("an x");
            (x, n.text().unwrap_or_default().to_string())
        })
        .collect()
}

#[test]
fn every_character_but_ascii_is_placed_alone() {
    // librsvg 2.54 places a text element's first character only and lays the rest out in
    // the font's own advances (no per-character x, no textLength): braille and box drawing
    // in a font of other widths ran past their panels. Each is an element of its own now.
    let text = std::fs::read_to_string(format!("{ROOT}/docs/explorer.svg")).unwrap();
    let elements = text_elements(&text);
    assert!(elements.len() > 100);
    for (x, chars) in &elements {
        if !chars.is_ascii() {
            assert_eq!(
                chars.chars().count(),
                1,
                "one character at x = {x}: {chars:?}"
            );
        }
    }
}

/// The picture's first font, DejaVu Sans Mono, where it is installed (Debian's
/// fonts-dejavu-core), as the only font resvg may use.
fn monospace_fonts() -> Option<resvg::usvg::fontdb::Database> {
    let mut db = resvg::usvg::fontdb::Database::new();
    for file in ["DejaVuSansMono.ttf", "DejaVuSansMono-Bold.ttf"] {
        let path = std::path::Path::new("/usr/share/fonts/truetype/dejavu").join(file);
        db.load_font_data(std::fs::read(path).ok()?);
    }
    db.set_monospace_family("DejaVu Sans Mono");
    Some(db)
}

#[test]
fn resvg_draws_every_text_inside_its_cells() {
    let fonts = monospace_fonts();
    let what = "DejaVu Sans Mono (for resvg to lay text out in)";
    let (true, Some(db)) = (present(what, fonts.is_some()), fonts) else {
        return;
    };
    let text = std::fs::read_to_string(format!("{ROOT}/docs/explorer.svg")).unwrap();
    let options = resvg::usvg::Options {
        fontdb: std::sync::Arc::new(db),
        ..resvg::usvg::Options::default()
    };
    let tree = resvg::usvg::Tree::from_str(&text, &options).unwrap();
    // usvg keeps the text elements in document order
    fn texts(group: &resvg::usvg::Group, out: &mut Vec<resvg::usvg::Rect>) {
        for node in group.children() {
            match node {
                resvg::usvg::Node::Group(g) => texts(g, out),
                resvg::usvg::Node::Text(t) => out.push(t.abs_bounding_box()),
                _ => {}
            }
        }
    }
    let mut boxes = Vec::new();
    texts(tree.root(), &mut boxes);
    let elements: Vec<(f64, String)> = text_elements(&text)
        .into_iter()
        .filter(|(_, t)| !t.trim().is_empty())
        .collect();
    assert_eq!(boxes.len(), elements.len(), "one laid-out text per element");
    for (bbox, (x, chars)) in boxes.iter().zip(&elements) {
        let cells = chars.chars().count() as f64 * 9.0;
        let (left, right) = (f64::from(bbox.left()), f64::from(bbox.right()));
        assert!(
            left >= x - 1.5 && right <= x + cells + 1.5,
            "{chars:?} at {x}..{}: drawn over {left}..{right}",
            x + cells
        );
    }
}

#[test]
fn rsvg_convert_draws_the_picture_if_it_is_here() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("explorer.png");
    let run = std::process::Command::new("rsvg-convert")
        .arg("-o")
        .arg(&png)
        .arg(format!("{ROOT}/docs/explorer.svg"))
        .output();
    let Ok(out) = run else {
        present("rsvg-convert (Debian's librsvg2-bin)", false);
        return;
    };
    crate::common::assert_success(&out);
    let data = std::fs::read(&png).unwrap();
    // a PNG of the picture's size: the IHDR's width and height
    assert_eq!(&data[1..4], b"PNG");
    let size = |at: usize| u32::from_be_bytes(data[at..at + 4].try_into().unwrap());
    assert_eq!((size(16), size(20)), (1188, 720));
}
