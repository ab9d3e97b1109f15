//! Units in doc comments are written `\[unit/s\]`: rustdoc takes an unescaped `[unit]` for
//! an intra-doc link and links it to the `()` primitive (the "unit" type), and shows the
//! brackets of `[unit/s]` as a broken link would look.

/// Every doc comment (`///`, `//!`) in `src/` writes its unit brackets escaped.
#[test]
fn unit_brackets_are_escaped_in_doc_comments() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src");
    let mut bad = Vec::new();
    let mut files = vec![std::path::PathBuf::from(dir)];
    while let Some(path) = files.pop() {
        if path.is_dir() {
            let entries = std::fs::read_dir(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
            files.extend(entries.map(|e| e.expect("directory entry").path()));
            continue;
        }
        if path.extension().is_none_or(|x| x != "rs") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        for (k, line) in text.lines().enumerate() {
            let doc = line.trim_start();
            if !(doc.starts_with("///") || doc.starts_with("//!")) {
                continue;
            }
            let unescaped = doc
                .match_indices("[unit")
                .any(|(i, _)| !doc[..i].ends_with('\\'));
            if unescaped {
                bad.push(format!("{}:{}: {}", path.display(), k + 1, line.trim()));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "unescaped [unit…] in doc comments:\n{}",
        bad.join("\n")
    );
}
