//! Every figure of `--figure NAME`: it builds, renders to valid SVG with its series, can be
//! printed (series told apart by hue and dash, points under lines, dark ticks, readable
//! text at small sizes), and the two new views report what they claim (Theorem 2 holds;
//! the spectrum decays like gamma^j).

use crate::common::{bin, fontdb, light, present, runs};
use resvg::usvg;
use scorelife::analysis::{self, FIGURES, FigureName, SelfSimilarity, Spectrum};
use scorelife::engine::params::Params;
use scorelife::engine::systems::cartpole;
use scorelife::present::figure::Role;
use scorelife::present::svg;
use scorelife::present::theme::Theme;
use std::collections::HashSet;

/// The figure's own defaults at a small order, so each test takes a moment.
fn quick(name: FigureName) -> Params {
    Params {
        order: 7,
        replan: 7,
        samples: 60,
        ..name.defaults()
    }
}

/// All `<text>` of an SVG document.
fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("valid XML");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text().map(str::to_string))
        .collect()
}

fn polylines(svg: &str) -> usize {
    let doc = roxmltree::Document::parse(svg).expect("valid XML");
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .count()
}

#[test]
fn every_figure_renders_with_its_series() {
    let theme = Theme::builtin("light").expect("light theme");
    let expected: [(&str, &[&str]); 9] = [
        (
            "origin",
            &["S(l, x)", "f(x, 0) (push left)", "f(x, 1) (push right)"],
        ),
        (
            "faber",
            &["order 1", "order 2", "order 4", "order 6", "order 7"],
        ),
        ("poly", &["Faber–Schauder", "poly deg 5", "samples"]),
        ("gammas", &["γ = 0.5", "γ = 0.6", "γ = 0.7", "γ = 0.8"]),
        (
            "episodes",
            &[
                "approximate controller: cumulative reward",
                "exact controller: cumulative reward",
                "approximate controller: cart position x",
                "exact controller: pole angle θ",
                "x (m)",
                "θ (°)",
            ],
        ),
        ("quadratic", &["Faber–Schauder", "poly deg 2", "samples"]),
        (
            "selfsim",
            &["S(l, x_N) directly", "window of S(·, x_0), rescaled"],
        ),
        ("spectrum", &["max |α_ij| at level j", "γ^j (γ = 0.5)"]),
        ("bound", &["certified", "log(1/γ)/log M"]),
    ];
    for (name, wanted) in expected {
        let figure = FigureName::parse(name).expect("known figure");
        let steps = figure.default_steps().min(60);
        let sheet = analysis::build(figure, &quick(figure), steps).expect("figure builds");
        let svg = svg::render_sheet(&sheet, &theme, 1000, 700).expect("renders");
        let all = texts(&svg).join("\n");
        for text in wanted {
            assert!(all.contains(text), "{name}: no {text:?} in\n{all}");
        }
        assert!(
            polylines(&svg) >= sheet.panels.len(),
            "{name}: every panel draws lines"
        );
        assert!(
            !svg.contains("NaN") && !svg.contains("inf"),
            "{name}: non-finite values in the file"
        );
    }
    assert_eq!(FIGURES.len(), expected.len());
}

#[test]
fn figure_defaults_are_the_papers() {
    let origin = FigureName::Origin.defaults();
    assert_eq!((origin.gamma, origin.state), (0.5, Some([0.0; 4].into())));
    let poly = FigureName::Poly.defaults();
    assert_eq!((poly.degree, poly.state), (5, Some(analysis::FIG3_STATE)));
    assert_eq!(FigureName::Quadratic.defaults().degree, 2);
    assert_eq!(analysis::FIG5_GAMMAS, [0.5, 0.6, 0.7, 0.8]);
}

#[test]
fn theorem_2_view_coincides_with_the_direct_function() {
    let params = quick(FigureName::Selfsim);
    let episode = params.run_episode(6).expect("episode");
    let sim = SelfSimilarity::compute(params.model().as_ref(), &episode, params.order)
        .expect("N below H");
    assert_eq!(sim.steps, 6);
    assert_eq!(sim.rescaled.len(), 129);
    let scale = sim.direct.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    assert!(
        sim.max_difference <= 1e-9 * scale,
        "{} vs {scale}",
        sim.max_difference
    );
    // and it is a real comparison: a wrong ψ_N would not coincide
    let off = sim
        .rescaled
        .iter()
        .zip(&sim.direct)
        .map(|(a, b)| (a[1] + 1.0 - b[1]).abs())
        .fold(0.0, f64::max);
    assert!(off > 0.5);
}

#[test]
fn spectrum_of_a_known_expansion() {
    // node values of 0.5^j-decaying hats: alpha_ij = 0.5^j exactly
    let faber = scorelife::engine::faber::Faber {
        base: 2,
        a0: 0.0,
        a1: 0.0,
        levels: (0..8).map(|j| vec![0.5f64.powi(j); 1 << j]).collect(),
    };
    let spectrum = Spectrum::of(&faber, 0.5);
    assert_eq!(spectrum.levels, spectrum.predicted);
    assert!((spectrum.fitted - 1.0).abs() < 1e-12, "{}", spectrum.fitted);
    assert!((Spectrum::of(&faber, 0.8).holder - (1.0f64 / 0.8).log2()).abs() < 1e-15);
}

#[test]
fn figure_flag_needs_export_and_a_known_name() {
    let run = |args: &[&str]| bin().args(args).output().expect("run");
    let out = run(&["--figure", "nope"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with("error: --figure nope: expected one of origin, faber"),
        "{stderr}"
    );
    let out = run(&["--figure", "origin"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--export"));
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("spectrum.svg");
    let out = run(&[
        "--figure",
        "spectrum",
        "--order",
        "6",
        "--gamma",
        "0.8",
        "--export",
        path.to_str().expect("utf-8"),
    ]);
    crate::common::assert_success(&out);
    let svg = std::fs::read_to_string(&path).expect("written");
    assert!(
        texts(&svg).join(" ").contains("γ^j (γ = 0.8)"),
        "the override reached the figure"
    );
}

fn sheet_svg(name: FigureName, width: u32, height: u32) -> String {
    let steps = name.default_steps().min(60);
    let sheet = analysis::build(name, &quick(name), steps).expect("figure builds");
    svg::render_sheet(&sheet, &light(), width, height).expect("renders")
}

/// (stroke, dash array) of the polylines with more than `min_points` points: the drawn
/// series, not their two-point legend swatches.
fn lines(doc: &roxmltree::Document, min_points: usize) -> Vec<(String, Option<String>)> {
    doc.descendants()
        .filter(|n| n.has_tag_name("polyline"))
        .filter(|n| {
            n.attribute("points")
                .unwrap_or_default()
                .split_whitespace()
                .count()
                > min_points
        })
        .map(|n| {
            (
                n.attribute("stroke").unwrap_or_default().to_lowercase(),
                n.attribute("stroke-dasharray").map(str::to_string),
            )
        })
        .collect()
}

#[test]
fn partial_sums_differ_in_hue_and_dash() {
    let svg = sheet_svg(FigureName::Faber, 1200, 900);
    let doc = roxmltree::Document::parse(&svg).expect("xml");
    // orders 1, 2, 4, 6 and 7: 3, 5, 17, 65 and 129 points
    let lines = lines(&doc, 2);
    assert_eq!(lines.len(), 5, "{lines:?}");
    let hues: HashSet<&String> = lines.iter().map(|(c, _)| c).collect();
    assert_eq!(hues.len(), 5, "one hue per partial sum: {lines:?}");
    let dashes: HashSet<&Option<String>> = lines.iter().map(|(_, d)| d).collect();
    assert_eq!(dashes.len(), 5, "one dash per partial sum: {lines:?}");
    // the full expansion (the last, finest line) is solid, the partial sums dashed
    assert_eq!(lines[4].1, None);
    assert!(lines[..4].iter().all(|(_, d)| d.is_some()));
    // and the legend shows the same dashes
    let swatches: HashSet<Option<String>> = doc
        .descendants()
        .filter(|n| {
            n.has_tag_name("polyline")
                && n.attribute("points")
                    .unwrap_or_default()
                    .split_whitespace()
                    .count()
                    == 2
        })
        .map(|n| n.attribute("stroke-dasharray").map(str::to_string))
        .collect();
    for (_, dash) in &lines {
        assert!(swatches.contains(dash), "legend swatch for {dash:?}");
    }
}

#[test]
fn rescaled_points_are_rings_under_the_line() {
    let svg = sheet_svg(FigureName::Selfsim, 1200, 900);
    let doc = roxmltree::Document::parse(&svg).expect("xml");
    let (r, g, b) = light().reference.rgb();
    let reference = format!("#{r:02x}{g:02x}{b:02x}");
    let nodes: Vec<roxmltree::Node> = doc.descendants().collect();
    let rings: Vec<usize> = (0..nodes.len())
        .filter(|&i| {
            let n = nodes[i];
            n.has_tag_name("circle")
                && n.attribute("stroke")
                    .is_some_and(|c| c.eq_ignore_ascii_case(&reference))
        })
        .collect();
    assert!(rings.len() >= 129, "one ring per node: {}", rings.len());
    assert!(
        rings
            .iter()
            .all(|&i| nodes[i].attribute("fill") == Some("none")),
        "hollow"
    );
    // the direct function's line (129 points) comes after them, so it is drawn over them
    let line = (0..nodes.len())
        .rev()
        .find(|&i| {
            nodes[i].has_tag_name("polyline")
                && nodes[i]
                    .attribute("points")
                    .unwrap_or_default()
                    .split_whitespace()
                    .count()
                    == 129
        })
        .expect("the direct line");
    assert!(rings.iter().all(|&i| i < line), "rings under the line");
}

/// The relative luminance of a `#rrggbb` colour.
fn luminance(hex: &str) -> f64 {
    let v = u32::from_str_radix(hex.trim_start_matches('#'), 16).expect("hex colour");
    let [r, g, b] = [16, 8, 0].map(|s| f64::from((v >> s) & 0xff) / 255.0);
    0.2126 * r + 0.7152 * g + 0.0722 * b
}

#[test]
fn tick_labels_are_dark_enough_to_print() {
    let theme = light();
    let (r, g, b) = theme.muted.rgb();
    let muted = luminance(&format!("#{r:02x}{g:02x}{b:02x}"));
    let svg = sheet_svg(FigureName::Poly, 1200, 900);
    let doc = roxmltree::Document::parse(&svg).expect("xml");
    let ticks: Vec<roxmltree::Node> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter(|n| n.text().is_some_and(|t| t.trim().parse::<f64>().is_ok()))
        .collect();
    assert!(ticks.len() >= 10, "{} tick labels", ticks.len());
    for tick in ticks {
        let fill = tick.attribute("fill").expect("a fill");
        assert!(
            luminance(fill) < muted * 0.6,
            "tick {:?} in {fill}, not much darker than the muted colour",
            tick.text()
        );
    }
}

/// Every text of a rendered SVG with its inked bounds (x0, y0, x1, y1).
fn text_boxes(svg: &str) -> Vec<(String, [f32; 4])> {
    let options = usvg::Options {
        fontdb: std::sync::Arc::new(fontdb()),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).expect("usvg parses");
    let mut out = Vec::new();
    fn walk(group: &usvg::Group, out: &mut Vec<(String, [f32; 4])>) {
        for node in group.children() {
            match node {
                usvg::Node::Group(g) => walk(g, out),
                usvg::Node::Text(t) => {
                    let text: String = t.chunks().iter().map(|c| c.text()).collect();
                    // the glyphs' bounds, through the text's own transform (rotation)
                    let local = t.flattened().bounding_box();
                    let b = local.transform(t.abs_transform()).unwrap_or(local);
                    out.push((text, [b.left(), b.top(), b.right(), b.bottom()]));
                }
                _ => {}
            }
        }
    }
    walk(tree.root(), &mut out);
    out
}

#[test]
fn small_figures_keep_readable_text_that_does_not_collide() {
    if !present(
        "the DejaVu fonts (to measure text with)",
        !fontdb().is_empty(),
    ) {
        return;
    }
    let (width, height) = (500, 350);
    for (name, figure) in FIGURES {
        let svg = sheet_svg(figure, width, height);
        let doc = roxmltree::Document::parse(&svg).expect("xml");
        for text in doc.descendants().filter(|n| n.has_tag_name("text")) {
            let size: f64 = text
                .attribute("font-size")
                .and_then(|v| v.parse().ok())
                .expect("a font size");
            assert!(size >= 9.5, "{name}: {:?} at {size} px", text.text());
        }
        let boxes = text_boxes(&svg);
        assert!(!boxes.is_empty());
        for (text, [x0, y0, x1, y1]) in &boxes {
            assert!(
                *x0 >= 0.0 && *y0 >= 0.0 && *x1 <= width as f32 && *y1 <= height as f32,
                "{name}: {text:?} leaves the figure: {:?}",
                [x0, y0, x1, y1]
            );
        }
        for (i, (a, p)) in boxes.iter().enumerate() {
            for (b, q) in &boxes[i + 1..] {
                let overlap = p[0] < q[2] - 0.5
                    && q[0] < p[2] - 0.5
                    && p[1] < q[3] - 0.5
                    && q[1] < p[3] - 0.5;
                assert!(!overlap, "{name}: {a:?} {p:?} runs into {b:?} {q:?}");
            }
        }
    }
}

#[test]
fn every_figure_is_titled_by_its_name() {
    for (name, figure) in FIGURES {
        let steps = figure.default_steps().min(60);
        let sheet = analysis::build(figure, &quick(figure), steps).expect("builds");
        assert!(
            sheet.title.starts_with(&format!("{name} (")),
            "{name}: {}",
            sheet.title
        );
        if sheet.title.contains("x = (") || sheet.title.contains("x_0 = (") {
            assert!(sheet.title.contains("θ rad"), "{name}: the state's units");
        }
    }
}

#[test]
fn each_episode_has_its_own_step_axis_and_theta_is_in_degrees() {
    let sheet =
        analysis::build(FigureName::Episodes, &quick(FigureName::Episodes), 60).expect("builds");
    assert_eq!(sheet.panels.len(), 6);
    let steps = |column: usize| sheet.panels[column].x.bounds[1];
    // the exact run ends (θ leaves ±12°) long before the approximate one's 60 steps
    assert_eq!(steps(0), 60.0);
    assert!(steps(1) < 30.0, "{}", steps(1));
    for row in 0..3 {
        for column in 0..2 {
            let panel = &sheet.panels[2 * row + column];
            assert_eq!(panel.x.bounds[1], steps(column), "{}", panel.title);
            assert!(panel.x.label.contains("0.02 s"), "{}", panel.x.label);
        }
    }
    let theta = &sheet.panels[5];
    assert_eq!(theta.y.label, "θ (°)");
    let limit = theta.series[0].points[0][1];
    assert!((limit - 12.0).abs() < 1e-9, "limit at {limit}°");
    let last = theta
        .series
        .last()
        .expect("θ")
        .points
        .last()
        .expect("a point")[1];
    assert!(last.abs() > 12.0, "the exact run ends past ±12°: {last}");
}

/// The paper's four forces at a small order.
fn four_forces(name: FigureName) -> Params {
    let forces = cartpole::forces(&[-10.0, -5.0, 5.0, 10.0]).expect("forces");
    Params {
        order: 3,
        replan: 3,
        samples: 40,
        ..name.defaults().with_actions(forces)
    }
}

#[test]
fn every_figure_follows_an_m_ary_action_set() {
    let theme = Theme::builtin("light").expect("light theme");
    for (name, figure) in FIGURES {
        let params = four_forces(figure);
        let steps = figure.default_steps().min(30);
        let sheet = analysis::build(figure, &params, steps).expect("figure builds");
        let svg = svg::render_sheet(&sheet, &theme, 1000, 700).expect("renders");
        assert!(!svg.contains("NaN"), "{name}");
        let all = texts(&svg).join("\n");
        if figure != FigureName::Episodes {
            assert!(
                sheet.title.contains("forces -10,-5,5,10 N"),
                "{name}: {}",
                sheet.title
            );
        }
        // every function panel of l is drawn at the 4^3 + 1 nodes
        for panel in &sheet.panels {
            for series in &panel.series {
                if series.role == Role::Faber && panel.x.label == "l" {
                    assert_eq!(series.points.len(), 65, "{name}: {}", series.name);
                }
            }
        }
        match figure {
            FigureName::Origin => {
                // S(., x) and its four neighbours, one a force
                assert_eq!(sheet.panels.len(), 5);
                for label in [
                    "f(x, 0) (push -10 N)",
                    "f(x, 1) (push -5 N)",
                    "f(x, 3) (push 10 N)",
                ] {
                    assert!(all.contains(label), "origin: no {label:?} in\n{all}");
                }
                assert!(sheet.title.contains("its 4 neighbours"));
            }
            FigureName::Selfsim => {
                let edges: Vec<f64> = sheet.panels[0]
                    .series
                    .iter()
                    .filter(|s| s.role == Role::Cursor)
                    .map(|s| s.points[0][0])
                    .collect();
                assert_eq!(edges.len(), 2);
                let width = 4f64.powi(-(steps as i32));
                assert!((edges[1] - edges[0] - width).abs() <= 1e-15, "{edges:?}");
                assert!(all.contains("φ_N + 4^-N"), "{all}");
            }
            FigureName::Spectrum => {
                assert!(all.contains("log(1/γ)/log 4"), "{all}");
                assert!(all.contains("fitted decay 4^(-"), "{all}");
            }
            _ => {}
        }
    }
}

#[test]
fn both_controllers_of_the_episodes_figure_use_the_action_set() {
    let params = four_forces(FigureName::Episodes);
    let [approx, exact] = analysis::basin::controllers(&params);
    assert_eq!(approx.actions, params.actions);
    assert_eq!(exact.actions, params.actions);
    // the exact-paper preset for four actions: order 5, replanning every 5 steps
    assert_eq!((exact.order, exact.replan), (5, 5));
    for p in [approx, exact] {
        let episode = p.run_episode(6).expect("episode");
        assert!(episode.trajectory.iter().all(|t| t.action < 4));
    }
}

#[test]
fn theorem_2_view_holds_for_four_actions() {
    let params = four_forces(FigureName::Selfsim);
    let episode = params.run_episode(3).expect("episode");
    let sim = SelfSimilarity::compute(params.model().as_ref(), &episode, params.order)
        .expect("N below H");
    assert_eq!(sim.rescaled.len(), 65);
    let scale = sim.direct.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
    assert!(sim.max_difference <= 1e-9 * scale, "{}", sim.max_difference);
    // phi_N is the value of the three digits taken, in base 4
    let digits: Vec<u8> = episode.trajectory.iter().map(|t| t.action).collect();
    let phi = digits
        .iter()
        .rev()
        .fold(0.0, |acc, &d| (acc + f64::from(d)) / 4.0);
    assert_eq!(sim.phi, phi);
}

#[test]
fn spectrum_exponent_is_log_1_over_gamma_over_log_m() {
    // hats decaying like 0.5^j on a base-4 grid
    let faber = scorelife::engine::faber::Faber {
        base: 4,
        a0: 0.0,
        a1: 0.0,
        levels: (0..6)
            .map(|j| vec![0.5f64.powi(j); 3 * 4usize.pow(j as u32)])
            .collect(),
    };
    let spectrum = Spectrum::of(&faber, 0.5);
    assert_eq!(spectrum.levels, spectrum.predicted);
    assert!((spectrum.holder - 0.5).abs() < 1e-15, "{}", spectrum.holder);
    assert!((spectrum.fitted - 0.5).abs() < 1e-12, "{}", spectrum.fitted);
    let title = spectrum.panel(0.5).title;
    assert!(title.contains("log(1/γ)/log 4 = 0.500"), "{title}");
    // gamma at most 1/M: no Hölder exponent below 1 to speak of
    assert!(
        Spectrum::of(&faber, 0.2)
            .panel(0.2)
            .title
            .contains("γ ≤ 1/4")
    );
}

/// The share of a PNG-sized RGBA picture's pixels that differ from its first (background).
fn inked(rgba: &[u8]) -> f64 {
    let background = &rgba[..4];
    let pixels = rgba.len() / 4;
    let ink = rgba.chunks(4).filter(|p| *p != background).count();
    ink as f64 / pixels as f64
}

#[test]
fn every_figure_draws_in_resvg_and_in_librsvg() {
    let dir = tempfile::tempdir().expect("temp dir");
    let librsvg = present("rsvg-convert (librsvg)", runs("rsvg-convert"));
    let fonts = fontdb();
    present("the DejaVu fonts", !fonts.is_empty());
    let options = usvg::Options {
        fontdb: std::sync::Arc::new(fonts),
        ..usvg::Options::default()
    };
    let (width, height) = (900, 650);
    for (name, figure) in FIGURES {
        let svg = sheet_svg(figure, width, height);
        // resvg: the document parses and draws, a fair part of it ink
        let tree = usvg::Tree::from_str(&svg, &options).expect("usvg parses");
        let mut pixmap = resvg::tiny_skia::Pixmap::new(width, height).expect("a pixmap");
        pixmap.fill(resvg::tiny_skia::Color::WHITE);
        resvg::render(&tree, Default::default(), &mut pixmap.as_mut());
        let share = inked(pixmap.data());
        assert!(share > 0.01, "{name}: resvg drew {share} of the pixels");
        // librsvg: rsvg-convert draws it at its size without a complaint
        if librsvg {
            let (file, png) = (
                dir.path().join(format!("{name}.svg")),
                dir.path().join(format!("{name}.png")),
            );
            std::fs::write(&file, &svg).expect("write");
            let out = std::process::Command::new("rsvg-convert")
                .arg("-o")
                .arg(&png)
                .arg(&file)
                .output()
                .expect("rsvg-convert runs");
            crate::common::assert_success(&out);
            assert!(
                out.stderr.is_empty(),
                "{name}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            let data = std::fs::read(&png).expect("png");
            assert_eq!(&data[1..4], b"PNG", "{name}");
            let size =
                |at: usize| u32::from_be_bytes(data[at..at + 4].try_into().expect("4 bytes"));
            assert_eq!((size(16), size(20)), (width, height), "{name}");
        }
    }
}
