//! Ordering by a floating-point key through one shared sort, for the solver and the page.
//!
//! Each `sort_by` with its own closure compiles its own copy of the standard library's sort (about
//! 8 KB of the browser build apiece). Here every ordering goes through [`argsort`], one sort of
//! `(key, index)` pairs, and only the cheap reordering is generic. Ties keep their input order, so
//! every function here is a stable sort, as `sort_by` is.

/// The indices `0..keys.len()` in ascending order of `keys` (IEEE 754 total order: −0 before +0,
/// NaN last), ties in index order.
pub fn argsort(keys: &[f64]) -> Vec<usize> {
    let mut pairs: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
    pairs.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    pairs.into_iter().map(|(_, i)| i).collect()
}

/// Reorder `items` by ascending `key` (total order, ties kept in place): a stable sort.
pub fn sort_by_f64_key<T>(items: &mut Vec<T>, key: impl Fn(&T) -> f64) {
    let keys: Vec<f64> = items.iter().map(key).collect();
    let order = argsort(&keys);
    let mut slots: Vec<Option<T>> = std::mem::take(items).into_iter().map(Some).collect();
    // `order` is a permutation, so every slot is taken exactly once.
    items.extend(order.into_iter().filter_map(|i| slots[i].take()));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_as_the_standard_stable_sort_does() {
        // Keys with ties, signed zeros, infinities and a NaN; the payload shows stability.
        let keys = [
            3.0,
            -1.0,
            3.0,
            f64::NAN,
            0.0,
            -0.0,
            f64::INFINITY,
            -1.0,
            f64::NEG_INFINITY,
            2.5,
        ];
        let mut items: Vec<(f64, usize)> = keys.iter().copied().zip(0..).collect();
        let mut expected = items.clone();
        expected.sort_by(|a, b| a.0.total_cmp(&b.0));
        sort_by_f64_key(&mut items, |it| it.0);
        let ids = |v: &[(f64, usize)]| v.iter().map(|it| it.1).collect::<Vec<_>>();
        assert_eq!(ids(&items), ids(&expected));
        assert_eq!(argsort(&keys), ids(&expected));
        let mut empty: Vec<f64> = Vec::new();
        sort_by_f64_key(&mut empty, |x| *x);
        assert!(empty.is_empty());
    }
}
