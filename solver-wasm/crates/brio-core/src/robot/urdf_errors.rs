//! The XML parser's messages in a designer's words, with the line. urdf-rs reports neither
//! ("custom: missing field `link`"), so the culprit is found again in the text with the tag scanner.

use super::xml_scan::{tags, Tag};
use crate::error::Short;

/// Attributes that hold numbers, with how many (0: one or more).
const NUMERIC: [(&str, usize); 20] = [
    ("xyz", 3),
    ("rpy", 3),
    ("size", 3),
    ("scale", 3),
    ("rgba", 4),
    ("lower", 1),
    ("upper", 1),
    ("effort", 1),
    ("velocity", 1),
    ("value", 1),
    ("radius", 1),
    ("length", 1),
    ("multiplier", 1),
    ("offset", 1),
    ("ixx", 1),
    ("ixy", 1),
    ("ixz", 1),
    ("iyy", 1),
    ("iyz", 1),
    ("izz", 1),
];

/// Required attributes of each element.
const REQUIRED: [(&str, &[&str]); 10] = [
    ("robot", &["name"]),
    ("link", &["name"]),
    ("joint", &["name", "type"]),
    ("parent", &["link"]),
    ("child", &["link"]),
    ("mesh", &["filename"]),
    ("box", &["size"]),
    ("sphere", &["radius"]),
    ("cylinder", &["radius", "length"]),
    ("mass", &["value"]),
];

fn between<'a>(s: &'a str, open: &str, close: &str) -> Option<&'a str> {
    let from = s.find(open)? + open.len();
    s[from..].find(close).map(|to| &s[from..from + to])
}

fn first<'a>(text: &'a str, mut found: impl FnMut(&Tag<'a>) -> Option<String>) -> Option<String> {
    tags(text).filter(|t| !t.closing).find_map(|t| found(&t).map(|why| format!("line {}: {why}", t.line)))
}

/// A number attribute that does not read as its count of numbers.
fn bad_number(text: &str) -> Option<String> {
    first(text, |t| {
        NUMERIC.iter().find_map(|&(key, count)| {
            let v = t.attr(key)?;
            let parts: Vec<&str> = v.split_whitespace().collect();
            let parses = parts.iter().all(|p| p.parse::<f64>().is_ok());
            let wrong_count = key != "value" && count > 1 && parts.len() != count;
            if !parses {
                Some(format!("<{}> {key}=\"{}\" is not a number", t.name, Short(v)))
            } else if wrong_count || parts.is_empty() {
                Some(format!("<{}> {key}=\"{}\" needs {count} numbers, it has {}", t.name, Short(v), parts.len()))
            } else {
                None
            }
        })
    })
}

fn missing_attribute(text: &str, field: &str) -> Option<String> {
    first(text, |t| {
        let (_, needed) = REQUIRED.iter().find(|(name, _)| *name == t.name)?;
        (needed.contains(&field) && t.attr(field).is_none()).then(|| format!("<{}> needs a {field}=\"…\" attribute", t.name))
    })
}

/// A `<joint>` without its `<parent>` or `<child>` element.
fn missing_element(text: &str, field: &str) -> Option<String> {
    let mut open: Option<(usize, String, bool)> = None;
    for t in tags(text) {
        match (t.name, t.closing) {
            ("joint", false) if !t.self_closing => open = Some((t.line, t.attr("name").unwrap_or("").to_string(), false)),
            ("joint", false) => return Some(format!("line {}: joint '{}' needs a <{field} link=\"…\"/> element", t.line, t.attr("name").unwrap_or(""))),
            (name, false) if name == field => {
                if let Some(j) = open.as_mut() {
                    j.2 = true;
                }
            }
            ("joint", true) => {
                if let Some((line, name, false)) = open.take() {
                    return Some(format!("line {line}: joint '{name}' needs a <{field} link=\"…\"/> element"));
                }
            }
            _ => {}
        }
    }
    None
}

/// The first close tag that does not match, or an element never closed.
fn bad_nesting(text: &str) -> Option<String> {
    let mut stack: Vec<(&str, usize)> = Vec::new();
    for t in tags(text) {
        if t.closing {
            match stack.pop() {
                None => return Some(format!("line {}: </{}> closes nothing", t.line, t.name)),
                Some((open, at)) if open != t.name => {
                    return Some(format!("line {}: </{}> found where <{open}> (opened on line {at}) should close", t.line, t.name))
                }
                _ => {}
            }
        } else if !t.self_closing {
            stack.push((t.name, t.line));
        }
    }
    stack.pop().map(|(name, at)| format!("line {at}: <{name}> is never closed"))
}

/// `message`: urdf-rs's error text for `text`.
pub(crate) fn describe(message: &str, text: &str) -> String {
    let m = message.strip_prefix("custom: ").unwrap_or(message);
    let found = if let Some(field) = between(m, "missing field `", "`") {
        if field == "parent" || field == "child" {
            missing_element(text, field)
        } else {
            missing_attribute(text, field)
        }
    } else if m.contains("float") || m.contains("vector element count") || m.contains("digit") {
        bad_number(text)
    } else {
        bad_nesting(text)
    };
    found.unwrap_or_else(|| format!("the XML could not be read ({m})"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_kind_of_parser_error_gets_a_line() {
        let arm = |body: &str| format!("<robot name='r'>\n<link name='a'/>\n<link name='b'/>\n{body}\n</robot>");
        let cases = [
            (arm("<joint name='j' type='fixed'><parent/><child link='b'/></joint>"), "missing field `link`", "line 4: <parent> needs a link=\"…\" attribute"),
            (
                arm("<joint name='j' type='fixed'>\n<parent link='a'/></joint>"),
                "missing field `child`",
                "line 4: joint 'j' needs a <child link=\"…\"/> element",
            ),
            (
                arm("<joint name='j' type='fixed'><origin xyz='1 2'/></joint>"),
                "custom: Wrong vector element count",
                "line 4: <origin> xyz=\"1 2\" needs 3 numbers, it has 2",
            ),
            (arm("<joint name='j' type='fixed'><origin xyz='1 2 x'/></joint>"), "invalid float literal", "line 4: <origin> xyz=\"1 2 x\" is not a number"),
            (arm("</robt>"), "Elements not properly nested", "line 4: </robt> found where <robot> (opened on line 1) should close"),
        ];
        for (text, message, expected) in cases {
            assert_eq!(describe(message, &text), expected);
        }
    }
}
