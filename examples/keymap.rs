//! Prints the keymap table of docs/keys.md as Markdown:
//! `cargo run --example keymap`. A test in tests/it/tui.rs checks that docs/keys.md holds it.

fn main() {
    print!("{}", scorelife::command::keymap::markdown());
}
