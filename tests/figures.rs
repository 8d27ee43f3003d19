//! Every figure of `--figure NAME`: it builds, renders to valid SVG with its series, and the
//! two new views report what they claim (Theorem 2 holds; the spectrum decays like gamma^j).

use assert_cmd::Command;
use scorelife::analysis::{self, FIGURES, FigureName, SelfSimilarity, Spectrum};
use scorelife::engine::params::Params;
use scorelife::present::svg;
use scorelife::present::theme::Theme;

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
    let expected: [(&str, &[&str]); 8] = [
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
                "cumulative reward",
                "approximate controller: x and θ",
                "exact controller: x and θ",
            ],
        ),
        ("quadratic", &["Faber–Schauder", "poly deg 2", "samples"]),
        (
            "selfsim",
            &["S(l, x_N) directly", "window of S(·, x_0), rescaled"],
        ),
        ("spectrum", &["max |α_ij| at level j", "γ^j (γ = 0.5)"]),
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
    assert_eq!((origin.gamma, origin.state), (0.5, Some([0.0; 4])));
    let poly = FigureName::Poly.defaults();
    assert_eq!((poly.degree, poly.state), (5, Some(analysis::FIG3_STATE)));
    assert_eq!(FigureName::Quadratic.defaults().degree, 2);
    assert_eq!(analysis::FIG5_GAMMAS, [0.5, 0.6, 0.7, 0.8]);
}

#[test]
fn theorem_2_view_coincides_with_the_direct_function() {
    let params = quick(FigureName::Selfsim);
    let episode = params.run_episode(6).expect("episode");
    let sim = SelfSimilarity::compute(&params.model(), &episode, params.order).expect("N below H");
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
    let run = |args: &[&str]| {
        Command::cargo_bin("scorelife-tui")
            .expect("binary")
            .args(args)
            .output()
            .expect("run")
    };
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
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(&path).expect("written");
    assert!(
        texts(&svg).join(" ").contains("γ^j (γ = 0.8)"),
        "the override reached the figure"
    );
}
