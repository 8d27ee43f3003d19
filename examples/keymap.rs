//! Prints the keymap table of docs/keys.md as Markdown:
//! `cargo run --example keymap`. The test `keymap_doc_is_current` checks that
//! docs/keys.md holds it.

fn main() {
    print!("{}", scorelife::command::keymap::markdown());
}
