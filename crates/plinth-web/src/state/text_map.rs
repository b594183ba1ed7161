//! Small maps and sets of text keyed by field path, kept as sorted lists: the state's drafts, field problems and hidden series.
//!
//! They hold a handful of entries (the fields being typed in, the ones with a problem, the
//! series switched off), so a sorted `Vec` searched by bisection is as fast as a `BTreeMap`, and
//! its code is a fraction: each new key and value type of a `BTreeMap` compiles its own B-tree
//! (insertion, removal with its node merging and stealing, `retain`), about 11 KB of the page's
//! WebAssembly apiece, measured (BENCHMARKS.md, "Page size").

/// Text by path, in the order of the paths (as a `BTreeMap<String, String>` iterates).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TextMap(Vec<(String, String)>);

impl TextMap {
    /// An empty map.
    pub fn new() -> Self {
        Self(Vec::new())
    }

    fn find(&self, key: &str) -> Result<usize, usize> {
        self.0.binary_search_by(|(k, _)| k.as_str().cmp(key))
    }

    /// The text at `key`.
    pub fn get(&self, key: &str) -> Option<&String> {
        self.find(key).ok().map(|i| &self.0[i].1)
    }

    /// Whether there is text at `key`.
    pub fn contains_key(&self, key: &str) -> bool {
        self.find(key).is_ok()
    }

    /// Set the text at `key`; the text it replaces, if any.
    pub fn insert(&mut self, key: String, value: String) -> Option<String> {
        match self.find(&key) {
            Ok(i) => Some(std::mem::replace(&mut self.0[i].1, value)),
            Err(i) => {
                self.0.insert(i, (key, value));
                None
            }
        }
    }

    /// Remove the text at `key`, returning it.
    pub fn remove(&mut self, key: &str) -> Option<String> {
        self.find(key).ok().map(|i| self.0.remove(i).1)
    }

    /// Keep only the entries `keep` says, in order.
    pub fn retain(&mut self, mut keep: impl FnMut(&String, &mut String) -> bool) {
        self.0.retain_mut(|(k, v)| keep(k, v));
    }

    /// Remove every entry.
    pub fn clear(&mut self) {
        self.0.clear();
    }

    /// No entry.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Every entry, in the order of the paths.
    pub fn iter(&self) -> impl Iterator<Item = (&String, &String)> {
        self.0.iter().map(|(k, v)| (k, v))
    }
}

impl<'a> IntoIterator for &'a TextMap {
    type Item = (&'a String, &'a String);
    type IntoIter = std::iter::Map<
        std::slice::Iter<'a, (String, String)>,
        fn(&'a (String, String)) -> (&'a String, &'a String),
    >;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter().map(|(k, v)| (k, v))
    }
}

impl std::ops::Index<&str> for TextMap {
    type Output = String;

    /// The text at `key`; panics when there is none (as a map's index does).
    fn index(&self, key: &str) -> &String {
        match self.get(key) {
            Some(v) => v,
            None => panic!("no entry at {key}"),
        }
    }
}

/// A set of names, in order (as a `BTreeSet<String>` iterates).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct TextSet(Vec<String>);

impl TextSet {
    /// An empty set.
    pub fn new() -> Self {
        Self(Vec::new())
    }

    fn find(&self, name: &str) -> Result<usize, usize> {
        self.0.binary_search_by(|k| k.as_str().cmp(name))
    }

    /// Every name, in order.
    pub fn iter(&self) -> impl Iterator<Item = &String> {
        self.0.iter()
    }

    /// Whether `name` is in the set.
    pub fn contains(&self, name: &str) -> bool {
        self.find(name).is_ok()
    }

    /// Add `name`; whether it was not there.
    pub fn insert(&mut self, name: String) -> bool {
        match self.find(&name) {
            Ok(_) => false,
            Err(i) => {
                self.0.insert(i, name);
                true
            }
        }
    }

    /// Remove `name`; whether it was there.
    pub fn remove(&mut self, name: &str) -> bool {
        self.find(name).map(|i| self.0.remove(i)).is_ok()
    }

    /// Remove every name.
    pub fn clear(&mut self) {
        self.0.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::{BTreeMap, BTreeSet};

    #[test]
    fn behaves_as_the_standard_ordered_map_and_set() {
        // The same operations on both, in an order that inserts before, between and after,
        // replaces, removes present and absent keys and retains: the same contents in the same
        // order every step.
        let mut mine = TextMap::new();
        let mut std_map = BTreeMap::new();
        let mut set = TextSet::new();
        let mut std_set = BTreeSet::new();
        let keys = ["m", "c", "x", "c", "a", "q", "m", "z", "b"];
        for (i, k) in keys.iter().enumerate() {
            let v = format!("{i}");
            assert_eq!(
                mine.insert(k.to_string(), v.clone()),
                std_map.insert(k.to_string(), v)
            );
            assert_eq!(set.insert(k.to_string()), std_set.insert(k.to_string()));
            if i % 3 == 2 {
                let gone = keys[i / 2];
                assert_eq!(mine.remove(gone), std_map.remove(gone));
                assert_eq!(set.remove(gone), std_set.remove(gone));
                assert_eq!(mine.remove("absent"), None);
            }
            let a: Vec<_> = mine.iter().collect();
            let b: Vec<_> = std_map.iter().collect();
            assert_eq!(a, b);
            for k in keys {
                assert_eq!(mine.get(k), std_map.get(k));
                assert_eq!(mine.contains_key(k), std_map.contains_key(k));
                assert_eq!(set.contains(k), std_set.contains(k));
            }
        }
        mine.retain(|k, _| k.as_str() > "c");
        std_map.retain(|k, _| k.as_str() > "c");
        assert_eq!(
            mine.iter().collect::<Vec<_>>(),
            std_map.iter().collect::<Vec<_>>()
        );
        assert_eq!(mine.len(), std_map.len());
        assert_eq!(mine["m"], std_map["m"]);
        mine.clear();
        set.clear();
        assert!(mine.is_empty() && !set.contains("m"));
    }
}
