//! The README's equation index against the code: every equation (1)-(40) has a row, and each
//! row's item exists in the file it names with `eq. (N)` in its doc comment.
use std::path::Path;

/// Equations that must be implemented, not only listed.
const REQUIRED: [u32; 13] = [2, 5, 7, 9, 10, 19, 23, 25, 27, 33, 36, 39, 40];

/// One row of the index: the equation and, unless it is not implemented, (file, item path).
type Row = (u32, Option<(String, Vec<String>)>);

fn index() -> Vec<Row> {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let start = readme.find("## Equation index").expect("README has an equation index");
    let section = &readme[start..];
    let section = &section[..section[3..].find("\n## ").map_or(section.len(), |end| end + 3)];
    section
        .lines()
        .filter(|line| line.starts_with("| ("))
        .map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let equation =
                cells[1].trim_matches(|c| c == '(' || c == ')').parse().expect("an equation number");
            let item = cells[2].strip_prefix('`').and_then(|c| c.strip_suffix('`')).map(|path| {
                let (file, item) = path.split_once("::").expect("file::item");
                (file.to_string(), item.split("::").map(String::from).collect())
            });
            if item.is_none() {
                assert_eq!(cells[2], "not implemented", "eq. ({equation}): {line}");
            }
            (equation, item)
        })
        .collect()
}

/// Whether a trimmed line defines `name` (a function, type or constant).
fn defines(line: &str, name: &str) -> bool {
    let line =
        ["pub(crate) ", "pub(super) ", "pub "].iter().find_map(|p| line.strip_prefix(p)).unwrap_or(line);
    ["fn ", "struct ", "enum ", "const ", "type ", "trait "].iter().any(|keyword| {
        line.strip_prefix(keyword)
            .and_then(|rest| rest.strip_prefix(name))
            .is_some_and(|rest| rest.starts_with(['(', '<', ' ', ':', ';', '{']))
    })
}

/// The doc comment right above the definition of `item` (`Type::name` looks inside `impl Type`).
fn doc_of(source: &str, item: &[String]) -> Option<String> {
    let lines: Vec<&str> = source.lines().map(str::trim).collect();
    let name = item.last()?;
    let from = match &item[..item.len() - 1] {
        [] => 0,
        [owner] => {
            lines.iter().position(|l| l.starts_with("impl") && l.split_whitespace().any(|w| w == owner))?
        }
        _ => return None,
    };
    let at = from + lines[from..].iter().position(|l| defines(l, name))?;
    let mut doc: Vec<&str> = lines[..at]
        .iter()
        .rev()
        .take_while(|l| l.starts_with("///") || l.starts_with("#["))
        .filter_map(|l| l.strip_prefix("///"))
        .collect();
    doc.reverse();
    Some(doc.join(" "))
}

#[test]
fn every_equation_has_one_row() {
    let numbers: Vec<u32> = index().iter().map(|(equation, _)| *equation).collect();
    assert_eq!(numbers, (1..=40).collect::<Vec<_>>(), "one row per equation, in order");
}

#[test]
fn every_listed_item_says_its_equation() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let rows = index();
    for (equation, item) in &rows {
        let Some((file, path)) = item else { continue };
        let source = std::fs::read_to_string(root.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        let doc = doc_of(&source, path)
            .unwrap_or_else(|| panic!("eq. ({equation}): no {} in {file}", path.join("::")));
        let tag = format!("eq. ({equation})");
        assert!(
            doc.contains(&tag),
            "eq. ({equation}): the doc of {file}::{} does not say {tag}: {doc}",
            path.join("::")
        );
    }
    for required in REQUIRED {
        assert!(
            rows.iter().any(|(equation, item)| *equation == required && item.is_some()),
            "eq. ({required}) must be implemented"
        );
    }
}
