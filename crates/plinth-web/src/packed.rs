//! The form in which results cross between the worker and the page: their numbers and their texts in one list each, written and read back in a fixed order by each result's own `pack` and `unpack`.
//!
//! serde-wasm-bindgen compiles a reader for each type it reads: the sweeps' and the studies'
//! results read as their own types (a dozen structs and enums) were the largest part of its
//! 34 KB of code. Packed, every message is two lists, and the lists cross as JavaScript values
//! of their own ([`Packed::to_js`]: a `Float64Array` and an array of strings), which needs no
//! serde at all: serde-wasm-bindgen for the `Packed` alone still cost 3.3 KB gzipped, more than
//! the page had left under its budget once the seed's figures were added (BENCHMARKS.md, "Page
//! size").

/// Numbers and texts, in the order their writer put them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Packed {
    /// The numbers (a missing value as NaN, a count or a marker as a number).
    pub numbers: Vec<f64>,
    /// The texts.
    pub texts: Vec<String>,
}

#[cfg(target_arch = "wasm32")]
impl Packed {
    /// The lists as one JavaScript value for `postMessage` (structured clone): `[numbers as a
    /// Float64Array, texts as an array of strings]`.
    pub fn to_js(&self) -> wasm_bindgen::JsValue {
        let texts = js_sys::Array::new();
        for t in &self.texts {
            texts.push(&wasm_bindgen::JsValue::from_str(t));
        }
        let numbers = js_sys::Float64Array::from(self.numbers.as_slice());
        js_sys::Array::of2(&numbers, &texts).into()
    }

    /// The lists back from what [`Packed::to_js`] made; `None` for any other value.
    pub fn from_js(value: &wasm_bindgen::JsValue) -> Option<Packed> {
        use wasm_bindgen::JsCast;
        let pair = value.dyn_ref::<js_sys::Array>()?;
        let numbers = pair.get(0).dyn_into::<js_sys::Float64Array>().ok()?;
        let texts = pair.get(1).dyn_into::<js_sys::Array>().ok()?;
        let texts: Option<Vec<String>> = texts.iter().map(|t| t.as_string()).collect();
        Some(Packed {
            numbers: numbers.to_vec(),
            texts: texts?,
        })
    }
}

/// A reader of a [`Packed`]'s lists, in order. Past the end of a list it reads NaN or an empty
/// text and notes that the lists were short; a count larger than what is left is short too, so no
/// loop runs past what was sent.
pub struct Reader {
    numbers: std::vec::IntoIter<f64>,
    texts: std::vec::IntoIter<String>,
    short: bool,
}

impl Reader {
    /// Read `packed` from its start.
    pub fn new(packed: Packed) -> Self {
        Self {
            numbers: packed.numbers.into_iter(),
            texts: packed.texts.into_iter(),
            short: false,
        }
    }

    /// The next number (NaN past the end).
    pub fn number(&mut self) -> f64 {
        self.numbers.next().unwrap_or_else(|| {
            self.short = true;
            f64::NAN
        })
    }

    /// The next number as a count, `None` for a negative marker (a count beyond what is left is
    /// short).
    pub fn count(&mut self) -> Option<usize> {
        let n = self.number();
        if n >= 0.0 && n <= (self.numbers.len() + self.texts.len()) as f64 {
            Some(n as usize)
        } else {
            self.short |= n.is_nan() || n >= 0.0;
            None
        }
    }

    /// The next number, NaN read as `None`.
    pub fn maybe(&mut self) -> Option<f64> {
        let n = self.number();
        (!n.is_nan()).then_some(n)
    }

    /// The next text (empty past the end).
    pub fn text(&mut self) -> String {
        self.texts.next().unwrap_or_else(|| {
            self.short = true;
            String::new()
        })
    }

    /// Note that what was read is not of the writer's shape.
    pub fn refuse(&mut self) {
        self.short = true;
    }

    /// `value` if every number and text was read and none was missing.
    pub fn finish<T>(mut self, value: T) -> Option<T> {
        let whole = !self.short && self.numbers.next().is_none() && self.texts.next().is_none();
        whole.then_some(value)
    }
}
