//! The WebDriver client (W3C WebDriver over HTTP to chromedriver) and the probes of the page
//! that every scenario uses: open it fresh, wait for its first solve, look at a canvas.

use crate::run::root;
use crate::setup::Toolchain;
use serde_json::{json, Value};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// W3C WebDriver's key for element references.
const ELEMENT_KEY: &str = "element-6066-11e4-a52e-4f735466cecf";
/// WebDriver's codes for special keys (W3C WebDriver, "keyboard actions").
pub(crate) const KEY_TAB: &str = "\u{E004}";
pub(crate) const KEY_ARROW_RIGHT: &str = "\u{E014}";
pub(crate) const KEY_ARROW_DOWN: &str = "\u{E015}";
pub(crate) const KEY_CONTROL: &str = "\u{E009}";
pub(crate) const KEY_SHIFT: &str = "\u{E008}";

/// Counts non-white pixels of a canvas and hashes its pixels, so "not blank" and "changed" are
/// checked on what was really drawn.
const CANVAS_PROBE: &str = "
const c = document.querySelector(arguments[0]);
if (!c) return null;
const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
let ink = 0, h = 2166136261;
for (let i = 0; i < d.length; i += 4) {
  if (d[i] < 250 || d[i+1] < 250 || d[i+2] < 250) ink++;
  h = Math.imul(h ^ (d[i] | (d[i+1] << 8) | (d[i+2] << 16)), 16777619) >>> 0;
}
return [ink, h];";

/// The text shown by the first element matching `css`.
pub(crate) fn text_of(driver: &Driver, css: &str) -> Result<String, String> {
    let v = driver.exec(
        "const e = document.querySelector(arguments[0]); return e ? e.innerText : null",
        json!([css]),
    )?;
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("no `{css}` on the page"))
}

/// The value of the first field matching `css`.
pub(crate) fn value_of(driver: &Driver, css: &str) -> Result<String, String> {
    let v = driver.exec(
        "const e = document.querySelector(arguments[0]); return e ? e.value : null",
        json!([css]),
    )?;
    v.as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("no field `{css}` on the page"))
}

/// Choose `value` in the select `id`, as a user does (a change event).
pub(crate) fn choose(driver: &Driver, id: &str, value: &str) -> Result<(), String> {
    let ok = driver.exec(
        "const s = document.getElementById(arguments[0]); if (!s) return false;
         s.value = arguments[1]; s.dispatchEvent(new Event('change', {bubbles: true})); return true;",
        json!([id, value]),
    )?;
    if ok == Value::Bool(true) {
        Ok(())
    } else {
        Err(format!("no select #{id}"))
    }
}

/// Open the page as a first-time visitor: no autosaved case from an earlier scenario.
pub(crate) fn open_fresh(driver: &Driver, url: &str) -> Result<(), String> {
    driver.goto(url)?;
    driver.exec("localStorage.clear()", json!([]))?;
    driver.goto(url)?;
    wait_ready(driver)
}

pub(crate) fn wait_ready(driver: &Driver) -> Result<(), String> {
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        let ready = driver.exec(
            "const s = document.getElementById('status'); return s ? (s.dataset.solveMs || null) : null",
            json!([]),
        )?;
        if !ready.is_null() {
            return Ok(());
        }
        if Instant::now() > deadline {
            let body = driver.exec("return document.body.innerText.slice(0, 500)", json!([]))?;
            return Err(format!(
                "the page never reported a first solve (body text: {body})"
            ));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// Wait until `done` holds, or fail with `what` after 10 s.
pub(crate) fn wait_for(
    what: &str,
    done: impl FnMut() -> Result<bool, String>,
) -> Result<(), String> {
    wait_within(10, what, done)
}

/// Wait until `done` holds, or fail with `what` after `seconds` (longer for work on the worker
/// thread, which a loaded machine slows).
pub(crate) fn wait_within(
    seconds: u64,
    what: &str,
    mut done: impl FnMut() -> Result<bool, String>,
) -> Result<(), String> {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    while !done()? {
        if Instant::now() > deadline {
            return Err(format!("after {seconds} s, {what}"));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    Ok(())
}

/// The first table under `css`: each row's cells' text, the header row first (by textContent:
/// a table out of view is not rendered); empty when there is none.
pub(crate) fn table_rows(driver: &Driver, css: &str) -> Result<Vec<Vec<String>>, String> {
    let v = driver.exec(
        "const t = document.querySelector(arguments[0] + ' table');
         if (!t) return [];
         return [...t.querySelectorAll('tr')].map(r => [...r.children].map(c => c.textContent));",
        json!([css]),
    )?;
    serde_json::from_value(v).map_err(|e| e.to_string())
}

pub(crate) fn canvas(driver: &Driver, selector: &str) -> Result<(u64, u64), String> {
    let v = driver.exec(CANVAS_PROBE, json!([selector]))?;
    match (
        v.get(0).and_then(Value::as_u64),
        v.get(1).and_then(Value::as_u64),
    ) {
        (Some(ink), Some(hash)) => Ok((ink, hash)),
        _ => Err(format!("no canvas `{selector}` on the page")),
    }
}

pub(crate) fn no_error_banner(driver: &Driver) -> Result<(), String> {
    let banner = driver.exec(
        "const b = document.getElementById('panic-banner'); return b && !b.hidden ? b.innerText : null",
        json!([]),
    )?;
    match banner.as_str() {
        Some(text) => Err(format!("the page shows an error banner: {text}")),
        None => Ok(()),
    }
}

/// A chromedriver process and one browser session.
pub struct Driver {
    base: String,
    child: std::cell::RefCell<Child>,
}

impl Driver {
    pub(crate) fn start(tc: &Toolchain, profile: &str) -> Result<Driver, String> {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .map_err(|e| format!("no free port for chromedriver: {e}"))?
            .port();
        let child = Command::new(&tc.chromedriver)
            .arg(format!("--port={port}"))
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot start {}: {e}", tc.chromedriver.display()))?;
        let server = format!("http://127.0.0.1:{port}");
        let deadline = Instant::now() + Duration::from_secs(30);
        while ureq::get(&format!("{server}/status")).call().is_err() {
            if Instant::now() > deadline {
                return Err("chromedriver did not answer within 30 s".into());
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        let user_dir = root().join("target").join("e2e").join(profile);
        let _ = std::fs::remove_dir_all(&user_dir);
        let caps = json!({"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            // A page of ours loads in well under a second; a minute means the browser is stuck.
            "timeouts": {"pageLoad": 60000},
            "goog:chromeOptions": {
                "binary": tc.chromium.to_string_lossy(),
                "args": [
                    "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    "--disable-quic", "--no-first-run", "--disable-background-networking",
                    "--disable-component-update", "--disable-sync", "--window-size=1280,900",
                    format!("--user-data-dir={}", user_dir.display()),
                ]
            }
        }}});
        let reply = post(&format!("{server}/session"), caps)?;
        let session = reply["sessionId"]
            .as_str()
            .ok_or_else(|| format!("chromedriver gave no session: {reply}"))?;
        Ok(Driver {
            base: format!("{server}/session/{session}"),
            child: std::cell::RefCell::new(child),
        })
    }

    /// Open `url`. A navigation that chromedriver gives up on with "Timed out receiving message
    /// from renderer" (a freshly started Chromium's renderer starved on a loaded machine: seen
    /// once in many runs, the same navigation then takes 3 s) is tried once more; any other
    /// failure, or a second one, is the scenario's.
    pub(crate) fn goto(&self, url: &str) -> Result<(), String> {
        let go = || post(&format!("{}/url", self.base), json!({ "url": url })).map(|_| ());
        match go() {
            Err(e) if e.contains("Timed out receiving message from renderer") => {
                go().map_err(|again| format!("{again} (after a first time-out: {e})"))
            }
            other => other,
        }
    }

    pub(crate) fn exec(&self, script: &str, args: Value) -> Result<Value, String> {
        post(
            &format!("{}/execute/sync", self.base),
            json!({ "script": script, "args": args }),
        )
    }

    pub(crate) fn exec_async(&self, script: &str, args: Value) -> Result<Value, String> {
        post(
            &format!("{}/execute/async", self.base),
            json!({ "script": script, "args": args }),
        )
    }

    /// A Chrome DevTools Protocol command (chromedriver's `goog/cdp/execute`), e.g. a script
    /// that runs before the page's own.
    pub(crate) fn cdp(&self, cmd: &str, params: Value) -> Result<Value, String> {
        post(
            &format!("{}/goog/cdp/execute", self.base),
            json!({ "cmd": cmd, "params": params }),
        )
    }

    pub(crate) fn find(&self, css: &str) -> Result<String, String> {
        let v = post(
            &format!("{}/element", self.base),
            json!({ "using": "css selector", "value": css }),
        )
        .map_err(|e| format!("no element `{css}`: {e}"))?;
        v[ELEMENT_KEY]
            .as_str()
            .map(str::to_string)
            .ok_or_else(|| format!("no element `{css}` (WebDriver said {v})"))
    }

    /// Clear the input matching `css` and type `text` into it, as a user replaces a value.
    pub(crate) fn retype(&self, css: &str, text: &str) -> Result<(), String> {
        let element = self.find(css)?;
        self.clear(&element)?;
        self.send_keys(&element, text)
    }

    pub(crate) fn clear(&self, element: &str) -> Result<(), String> {
        post(&format!("{}/element/{element}/clear", self.base), json!({})).map(|_| ())
    }

    /// Real key events, so the page sees `input` events as a user's typing; returns once the page
    /// has applied them (a costly edit makes the next keys coalesce into an animation frame).
    pub(crate) fn send_keys(&self, element: &str, text: &str) -> Result<(), String> {
        post(
            &format!("{}/element/{element}/value", self.base),
            json!({ "text": text }),
        )?;
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let pending = self.exec(
                "const s = document.getElementById('status'); return s ? s.dataset.pending === '1' : false",
                json!([]),
            )?;
            if pending != Value::Bool(true) {
                return Ok(());
            }
            if Instant::now() > deadline {
                return Err("the page still holds a coalesced edit after 10 s".into());
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Key presses to whatever has the focus (W3C WebDriver key actions).
    pub(crate) fn keys(&self, text: &str) -> Result<(), String> {
        let mut actions = Vec::new();
        for c in text.chars() {
            actions.push(json!({"type": "keyDown", "value": c.to_string()}));
            actions.push(json!({"type": "keyUp", "value": c.to_string()}));
        }
        post(
            &format!("{}/actions", self.base),
            json!({"actions": [{"type": "key", "id": "keyboard", "actions": actions}]}),
        )
        .map(|_| ())
    }

    /// One chord to whatever has the focus: the keys pressed in order, held, then released
    /// (e.g. `[KEY_CONTROL, "z"]`); returns once the page has applied it.
    pub(crate) fn chord(&self, keys: &[&str]) -> Result<(), String> {
        let down = keys.iter().map(|k| json!({"type": "keyDown", "value": k}));
        let up = keys
            .iter()
            .rev()
            .map(|k| json!({"type": "keyUp", "value": k}));
        let actions: Vec<Value> = down.chain(up).collect();
        post(
            &format!("{}/actions", self.base),
            json!({"actions": [{"type": "key", "id": "keyboard", "actions": actions}]}),
        )
        .map(|_| ())
    }

    pub(crate) fn set_window(&self, width: u32, height: u32) -> Result<(), String> {
        post(
            &format!("{}/window/rect", self.base),
            json!({"width": width, "height": height}),
        )
        .map(|_| ())
    }

    pub(crate) fn screenshot(&self) -> Result<Vec<u8>, String> {
        use base64::Engine as _;
        let v = get(&format!("{}/screenshot", self.base))?;
        let b64 = v.as_str().ok_or("the screenshot reply holds no image")?;
        base64::engine::general_purpose::STANDARD
            .decode(b64)
            .map_err(|e| format!("screenshot is not base64: {e}"))
    }

    /// The page printed to PDF (W3C WebDriver "Print Page", A4 portrait, backgrounds off).
    pub(crate) fn print_pdf(&self) -> Result<Vec<u8>, String> {
        use base64::Engine as _;
        let page = json!({"width": 21.0, "height": 29.7});
        let v = post(&format!("{}/print", self.base), json!({ "page": page }))?;
        let b64 = v.as_str().ok_or("the print reply holds no PDF")?;
        base64::engine::general_purpose::STANDARD
            .decode(b64)
            .map_err(|e| format!("the PDF is not base64: {e}"))
    }

    pub(crate) fn quit(&self) {
        let _ = ureq::delete(&self.base).call();
        let _ = self.child.borrow_mut().kill();
        let _ = self.child.borrow_mut().wait();
    }
}

fn post(url: &str, body: Value) -> Result<Value, String> {
    reply(ureq::post(url).send_json(body))
}

fn get(url: &str) -> Result<Value, String> {
    reply(ureq::get(url).call())
}

fn reply(result: Result<ureq::Response, ureq::Error>) -> Result<Value, String> {
    match result {
        Ok(resp) => {
            let v: Value = resp
                .into_json()
                .map_err(|e| format!("bad WebDriver reply: {e}"))?;
            Ok(v["value"].clone())
        }
        Err(ureq::Error::Status(code, resp)) => {
            let v: Value = resp.into_json().unwrap_or(Value::Null);
            Err(format!(
                "WebDriver error {code}: {}",
                v["value"]["message"].as_str().unwrap_or("(no message)")
            ))
        }
        Err(e) => Err(format!("WebDriver request failed: {e}")),
    }
}

/// The readout under `chart` with the pointer over its middle.
pub(crate) fn readout_at_middle(driver: &Driver, chart: &str) -> Result<String, String> {
    let v = driver.exec(
        "const c = document.getElementById(arguments[0]); const r = c.getBoundingClientRect();
         c.dispatchEvent(new PointerEvent('pointermove', {bubbles: true,
           clientX: r.left + r.width / 2, clientY: r.top + r.height / 2}));
         const o = document.getElementById(arguments[0] + '-readout');
         return o ? o.textContent : '';",
        json!([chart]),
    )?;
    Ok(v.as_str().unwrap_or("").to_string())
}
