//! Explorer frame costs: the render of one frame at 200x60, and a key press to the redrawn
//! frame while a computation runs on the worker (both cores busy with it).
//!
//! cargo bench --bench render

use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use scorelife::engine::params::Preset;
use scorelife::present::theme::Theme;
use scorelife::tui::{Action, App, Options, view};
use std::hint::black_box;
use std::time::{Duration, Instant};

fn ready_app(order: u32) -> App {
    let mut params = Preset::ApproxPaper.params();
    params.order = order;
    let mut app = App::new(
        params,
        Theme::builtin("default").unwrap(),
        Options::default(),
    );
    app.wait_idle();
    for _ in 0..20 {
        app.update(Action::Step);
        app.wait_idle();
    }
    app
}

fn render(c: &mut Criterion) {
    let mut group = c.benchmark_group("render");
    for order in [10, 16] {
        let app = ready_app(order);
        let mut terminal = Terminal::new(TestBackend::new(200, 60)).unwrap();
        group.bench_function(format!("frame_200x60_order{order}"), |b| {
            b.iter(|| {
                terminal
                    .draw(|frame| view::render(black_box(&app), frame))
                    .unwrap();
            })
        });
    }
    group.finish();
}

/// Key press (update) to the frame drawn, while a curve of order 20 (a million rollouts)
/// is in flight; each sample makes sure one is.
fn key_during_work(c: &mut Criterion) {
    let mut app = ready_app(10);
    let mut terminal = Terminal::new(TestBackend::new(200, 60)).unwrap();
    let keep_busy = |app: &mut App| {
        if !app.busy() {
            // alternate between two heavy orders so each press asks for new work
            let action = if app.params().order >= 20 {
                Action::OrderDown
            } else {
                Action::OrderUp
            };
            while app.params().order < 19 {
                app.update(Action::OrderUp);
            }
            app.update(action);
        }
    };
    let mut all: Vec<Duration> = Vec::new();
    c.bench_function("key_to_frame_while_computing", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for i in 0..iters {
                keep_busy(&mut app);
                let action = if i % 2 == 0 {
                    Action::CursorRight
                } else {
                    Action::CursorLeft
                };
                let start = Instant::now();
                app.update(action);
                app.poll();
                terminal.draw(|frame| view::render(&app, frame)).unwrap();
                let took = start.elapsed();
                all.push(took);
                total += took;
            }
            total
        })
    });
    all.sort_unstable();
    let at = |q: f64| all[((all.len() - 1) as f64 * q) as usize];
    println!(
        "key_to_frame_while_computing: {} presses, median {:?}, p99 {:?}, worst {:?}",
        all.len(),
        at(0.5),
        at(0.99),
        at(1.0)
    );
    app.wait_idle();
}

criterion_group! {
    name = benches;
    config = Criterion::default().measurement_time(Duration::from_secs(4)).sample_size(30);
    targets = render, key_during_work
}
criterion_main!(benches);
