//! A first pass over URDF text, before the XML parser sees it: bounds the size and the nesting
//! depth (the parser recurses per element, so a deep file would overflow the stack), counts links
//! and joints against the limits, and records each joint's line so that errors about joints can
//! name it. Plain byte scanning: comments, processing instructions, CDATA and quoted attribute
//! values are skipped; anything malformed is left for the XML parser to report.

use crate::limits::{at_most, MAX_JOINTS, MAX_LINKS, MAX_URDF_BYTES, MAX_XML_DEPTH};
use crate::SolverError;

/// A `<joint>` directly under `<robot>`, as written.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct JointTag {
    pub name: String,
    pub joint_type: String,
    pub line: usize,
    pub has_limit: bool,
}

#[derive(Debug, Default)]
pub(crate) struct Scan {
    pub joints: Vec<JointTag>,
    pub links: usize,
}

impl Scan {
    /// The line of the joint named `name`, for messages.
    pub fn joint_line(&self, name: &str) -> Option<usize> {
        self.joints.iter().find(|j| j.name == name).map(|j| j.line)
    }
}

/// The value of attribute `key` in the text between a tag's name and its `>`.
fn attr<'a>(attrs: &'a str, key: &str) -> Option<&'a str> {
    let bytes = attrs.as_bytes();
    let mut i = 0;
    while let Some(off) = attrs[i..].find(key) {
        let at = i + off;
        let before_ok = at == 0 || bytes[at - 1].is_ascii_whitespace();
        let rest = attrs[at + key.len()..].trim_start();
        if before_ok {
            if let Some(rest) = rest.strip_prefix('=') {
                let rest = rest.trim_start();
                if let Some(q) = rest.chars().next().filter(|c| *c == '"' || *c == '\'') {
                    return rest[1..].split(q).next();
                }
            }
        }
        i = at + key.len();
    }
    None
}

fn newlines(s: &str) -> usize {
    s.bytes().filter(|b| *b == b'\n').count()
}

/// One tag of the text, as written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Tag<'a> {
    pub name: &'a str,
    /// The text between the name and the `>` (attributes; a trailing `/` for a self-closing tag).
    pub attrs: &'a str,
    pub line: usize,
    pub closing: bool,
    pub self_closing: bool,
}

impl<'a> Tag<'a> {
    pub fn attr(&self, key: &str) -> Option<&'a str> {
        attr(self.attrs, key)
    }
}

/// The tags of `text` in order (comments, CDATA, declarations skipped).
pub(crate) struct Tags<'a> {
    text: &'a str,
    i: usize,
    line: usize,
}

pub(crate) fn tags(text: &str) -> Tags<'_> {
    Tags { text, i: 0, line: 1 }
}

impl<'a> Iterator for Tags<'a> {
    type Item = Tag<'a>;

    fn next(&mut self) -> Option<Tag<'a>> {
        let text = self.text;
        loop {
            let off = text[self.i..].find('<')?;
            self.line += newlines(&text[self.i..self.i + off]);
            let start = self.i + off;
            let rest = &text[start..];
            let skip_to = |end: &str| rest.find(end).map_or(text.len(), |e| start + e + end.len());
            let special = ["<!--", "<![CDATA[", "<?", "<!"].iter().zip(["-->", "]]>", "?>", ">"]).find(|(open, _)| rest.starts_with(**open));
            if let Some((_, end)) = special {
                let end = skip_to(end);
                self.line += newlines(&text[start..end]);
                self.i = end;
                continue;
            }
            let closing = rest.starts_with("</");
            let name_at = if closing { 2 } else { 1 };
            let name_len = rest[name_at..].find(|c: char| c.is_whitespace() || c == '/' || c == '>').unwrap_or(rest.len() - name_at);
            let after_name = name_at + name_len;
            let mut quote = None;
            let mut close = rest.len();
            for (k, c) in rest[after_name..].char_indices() {
                match (quote, c) {
                    (None, '"' | '\'') => quote = Some(c),
                    (Some(q), c) if c == q => quote = None,
                    (None, '>') => {
                        close = after_name + k;
                        break;
                    }
                    _ => {}
                }
            }
            let attrs = rest.get(after_name..close).unwrap_or("");
            let tag = Tag { name: &rest[name_at..after_name], attrs, line: self.line, closing, self_closing: attrs.ends_with('/') };
            let end = (start + close + 1).min(text.len());
            self.line += newlines(&text[start..end]);
            self.i = end;
            return Some(tag);
        }
    }
}

/// Scans `text`; fails only on a limit (`tooLarge`, with the line where it is crossed).
pub(crate) fn scan(text: &str) -> Result<Scan, SolverError> {
    at_most("the URDF text (bytes)", text.len(), MAX_URDF_BYTES)?;
    let mut out = Scan::default();
    let mut stack: Vec<&str> = Vec::new();
    for tag in tags(text) {
        if tag.closing {
            stack.pop();
            continue;
        }
        let depth = stack.len() + 1;
        if depth > MAX_XML_DEPTH {
            return Err(SolverError::TooLarge { what: format!("the XML nesting depth (line {})", tag.line), size: depth, limit: MAX_XML_DEPTH });
        }
        match (depth, tag.name) {
            (2, "link") => {
                out.links += 1;
                at_most("the robot's links", out.links, MAX_LINKS)?;
            }
            (2, "joint") => {
                out.joints.push(JointTag {
                    name: tag.attr("name").unwrap_or_default().to_string(),
                    joint_type: tag.attr("type").unwrap_or_default().to_string(),
                    line: tag.line,
                    has_limit: false,
                });
                at_most("the robot's joints", out.joints.len(), MAX_JOINTS)?;
            }
            (3, "limit") if stack.last() == Some(&"joint") => {
                if let Some(j) = out.joints.last_mut() {
                    j.has_limit = true;
                }
            }
            _ => {}
        }
        if !tag.self_closing {
            stack.push(tag.name);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_joints_with_lines_and_limits() {
        let text = "<robot name='r'>\n<link name=\"a\"/>\n<!-- <joint name='x'> -->\n<joint name=\"j\" type=\"revolute\">\n<limit lower='0' upper='1'/>\n</joint>\n<joint name='k' type='prismatic'></joint></robot>";
        let s = scan(text).unwrap();
        assert_eq!(s.links, 1);
        assert_eq!(s.joints.len(), 2);
        assert_eq!((s.joints[0].name.as_str(), s.joints[0].line, s.joints[0].has_limit), ("j", 4, true));
        assert_eq!((s.joints[1].joint_type.as_str(), s.joints[1].line, s.joints[1].has_limit), ("prismatic", 7, false));
    }

    #[test]
    fn deep_nesting_is_refused_with_its_line() {
        let text = format!("<robot>\n{}{}</robot>", "<a>".repeat(100), "</a>".repeat(100));
        let e = scan(&text).unwrap_err();
        assert_eq!(e.kind(), "tooLarge");
        assert!(e.to_string().contains("line 2"), "{e}");
    }

    #[test]
    fn too_many_links_are_refused() {
        let text = format!("<robot>{}</robot>", "<link name='l'/>".repeat(MAX_LINKS + 1));
        assert_eq!(scan(&text).unwrap_err().kind(), "tooLarge");
    }

    #[test]
    fn quoted_angle_brackets_do_not_confuse_the_scan() {
        let s = scan("<robot><joint name='a>b' type=\"fixed\"/><link name='x'/></robot>").unwrap();
        assert_eq!(s.joints[0].name, "a>b");
        assert_eq!(s.links, 1);
    }
}
