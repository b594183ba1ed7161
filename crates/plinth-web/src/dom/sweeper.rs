//! The G sweep off the edits, on the page's side: a Web Worker running this same wasm module, or, where none can start, the main thread's idle time in slices shorter than a frame.
//!
//! Every request the state makes ([`crate::state::SweepJob`]) goes to the engine; every reply
//! comes back as `Msg::Swept` through [`Handle::receive_sweep`], which redraws only the sweep's
//! chart. The worker is this module's own wasm and JS glue: the script below imports the glue by
//! its URL (`import.meta.url` of the glue, so it works from any static host and sub-path) and
//! instantiates the page's compiled `WebAssembly.Module`, so nothing is downloaded twice. If the
//! worker cannot start, or fails later, the page falls back to idle time and resends the current
//! request: the sweep is late, never missing.

use super::{by_id, now_ms, outputs, Handle};
use crate::state::Msg;
use crate::study::StudyKey;
use crate::sweep_job::{SweepReply, SweepRequest, SweepRun};
use plinth_solver::error::joined;
use wasm_bindgen::closure::Closure;
use wasm_bindgen::prelude::wasm_bindgen;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{MessageEvent, Worker, WorkerOptions, WorkerType};

/// The worker's script: load the glue, instantiate the module it is sent, then hand every
/// message to the engine; messages that arrive while it starts are kept and handed over after.
const WORKER_SCRIPT: &str = r#"
self.onmessage = async (first) => {
  const waiting = [];
  self.onmessage = (e) => waiting.push(e.data);
  try {
    const glue = await import(first.data.glue);
    await glue.default({ module_or_path: first.data.module });
    const engine = new glue.SweepWorker();
    self.onmessage = (e) => engine.receive(e.data);
    self.postMessage({ ready: true });
    for (const data of waiting) engine.receive(data);
  } catch (err) {
    self.postMessage({ failed: String(err) });
  }
};
"#;

/// The longest the fallback computes in one go on the main thread (ms): well inside a 16 ms
/// frame, leaving room for the frame's own work.
const IDLE_SLICE_MS: f64 = 6.0;

/// A sweep running longer than this (ms) shows its progress.
const PROGRESS_AFTER_MS: f64 = 200.0;

#[wasm_bindgen]
extern "C" {
    /// The URL of this module's JS glue.
    #[wasm_bindgen(thread_local_v2, js_namespace = ["import", "meta"], js_name = url)]
    static GLUE_URL: String;
}

/// Where the sweeps are computed.
#[derive(Default)]
pub(super) enum Engine {
    /// Not started yet.
    #[default]
    None,
    /// A worker thread.
    Worker {
        worker: Worker,
        _on_message: Closure<dyn FnMut(MessageEvent)>,
        _on_error: Closure<dyn FnMut(web_sys::Event)>,
    },
    /// The main thread's idle time (the run boxed: it holds the whole case).
    Idle {
        run: Option<Box<SweepRun>>,
        scheduled: bool,
    },
}

/// The engine, the request it has now, and what the page's timers and tests read.
#[derive(Default)]
pub(super) struct Sweeper {
    engine: Engine,
    /// The latest request (resent if the worker fails).
    last: Option<SweepRequest>,
    /// When the latest request was sent (ms since navigation).
    sent_ms: f64,
    /// Requests whose sweep came back complete, latest last (at most 20): a burst of edits
    /// completes only its last.
    completed: Vec<u64>,
    /// Replies that redrew the sweep's chart.
    draws: u64,
}

impl Handle {
    /// Start the worker; where it cannot start, compute in idle time.
    pub(super) fn start_sweeper(&self) {
        let engine = match self.start_worker() {
            Ok(engine) => engine,
            Err(why) => {
                web_sys::console::warn_1(&JsValue::from_str(&format!(
                    "Plinth computes its sweeps on the main thread, in idle time: {why}"
                )));
                Engine::Idle {
                    run: None,
                    scheduled: false,
                }
            }
        };
        set_engine_attr(&engine);
        let mut page = self.0.borrow_mut();
        if matches!(engine, Engine::Idle { .. }) {
            // Through the update, not drawn now: the outputs are drawn after the first plot.
            crate::state::update(&mut page.app, Msg::SweepsOnMainThread);
        }
        page.sweeper.engine = engine;
    }

    fn start_worker(&self) -> Result<Engine, String> {
        let text = |e: JsValue| {
            e.as_string()
                .unwrap_or_else(|| "an error without a message".into())
        };
        let parts = js_sys::Array::of1(&JsValue::from_str(WORKER_SCRIPT));
        let options = web_sys::BlobPropertyBag::new();
        options.set_type("text/javascript");
        let blob =
            web_sys::Blob::new_with_str_sequence_and_options(&parts, &options).map_err(text)?;
        let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(text)?;
        let worker_options = WorkerOptions::new();
        worker_options.set_type(WorkerType::Module);
        let worker = Worker::new_with_options(&url, &worker_options).map_err(text)?;
        let page = self.clone();
        let on_message = Closure::<dyn FnMut(MessageEvent)>::new(move |e: MessageEvent| {
            page.worker_said(e.data());
        });
        let page = self.clone();
        let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |e: web_sys::Event| {
            e.prevent_default();
            page.fall_back("the worker stopped with an error");
        });
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));
        let first = js_sys::Object::new();
        let glue = GLUE_URL.with(|url| url.clone());
        let _ = js_sys::Reflect::set(&first, &"glue".into(), &JsValue::from_str(&glue));
        let _ = js_sys::Reflect::set(&first, &"module".into(), &wasm_bindgen::module());
        worker.post_message(&first).map_err(text)?;
        Ok(Engine::Worker {
            worker,
            _on_message: on_message,
            _on_error: on_error,
        })
    }

    /// A message from the worker: started, failed to start, or a reply.
    fn worker_said(&self, data: JsValue) {
        let field = |name: &str| js_sys::Reflect::get(&data, &name.into()).ok();
        if field("ready").is_some_and(|v| v.is_truthy()) {
            return;
        }
        if let Some(why) = field("failed").and_then(|v| v.as_string()) {
            self.fall_back(&format!("the worker could not start: {why}"));
            return;
        }
        match crate::packed::Packed::from_js(&data).and_then(SweepReply::unpack) {
            Some(reply) => self.receive_sweep(reply),
            None => self.fall_back("a reply of the worker could not be read"),
        }
    }

    /// Stop using the worker and compute in idle time from now on, starting with the current
    /// request.
    fn fall_back(&self, why: &str) {
        web_sys::console::warn_1(&JsValue::from_str(&format!(
            "Plinth computes its sweeps on the main thread from now on, in idle time: {why}"
        )));
        let last = {
            let mut page = self.0.borrow_mut();
            if let Engine::Worker { worker, .. } = &page.sweeper.engine {
                worker.terminate();
            }
            page.sweeper.engine = Engine::Idle {
                run: None,
                scheduled: false,
            };
            set_engine_attr(&page.sweeper.engine);
            crate::state::update(&mut page.app, Msg::SweepsOnMainThread);
            page.sweeper.last.clone()
        };
        if let Some(request) = last {
            self.send_sweep(request);
        }
    }

    /// Send the state's sweep request, if it has one.
    pub(super) fn send_pending_sweep(&self) {
        let request = self.0.borrow_mut().app.sweep_job.take_request();
        if let Some(request) = request {
            self.send_sweep(request);
        }
    }

    fn send_sweep(&self, request: SweepRequest) {
        let mut idle_reply = None;
        {
            let mut page = self.0.borrow_mut();
            let sweeper = &mut page.sweeper;
            sweeper.sent_ms = now_ms();
            sweeper.last = Some(request.clone());
            match &mut sweeper.engine {
                Engine::Worker { worker, .. } => {
                    let _ = worker.post_message(&request.pack().to_js());
                }
                // The seed's figures take steps of a tenth of a second or more: never here.
                Engine::Idle { run, .. } => match SweepRun::start(&SweepRequest {
                    studies: request
                        .studies
                        .iter()
                        .filter(|k| **k != StudyKey::Paper)
                        .copied()
                        .collect(),
                    ..request
                }) {
                    Ok(started) => {
                        let mut started = started.map(Box::new);
                        // As the worker: what does not depend on the edit is kept.
                        if let (Some(new), Some(old)) = (started.as_mut(), run.take()) {
                            new.carry_over(*old);
                        }
                        *run = started;
                    }
                    Err(reply) => {
                        *run = None;
                        idle_reply = Some(reply);
                    }
                },
                Engine::None => {}
            }
        }
        if let Some(reply) = idle_reply {
            self.receive_sweep(reply);
        }
        self.schedule_idle();
    }

    /// Ask for idle time for the fallback's next slice, when it has work.
    fn schedule_idle(&self) {
        {
            let mut page = self.0.borrow_mut();
            let Engine::Idle { run, scheduled } = &mut page.sweeper.engine else {
                return;
            };
            if run.as_ref().is_none_or(|r| r.done()) || *scheduled {
                return;
            }
            *scheduled = true;
        }
        let page = self.clone();
        let slice = Closure::once_into_js(move |deadline: JsValue| {
            // The deadline says how long the browser can spare; without one (a timer), a slice.
            let spare = deadline
                .dyn_into::<web_sys::IdleDeadline>()
                .map(|d| d.time_remaining())
                .unwrap_or(IDLE_SLICE_MS);
            page.idle_slice(spare.clamp(1.0, IDLE_SLICE_MS));
        });
        super::when_idle(&slice);
    }

    fn idle_slice(&self, budget_ms: f64) {
        let replies = {
            let mut page = self.0.borrow_mut();
            let Engine::Idle { run, scheduled } = &mut page.sweeper.engine else {
                return;
            };
            *scheduled = false;
            let Some(job) = run.as_mut() else {
                return;
            };
            // A run done is kept: the next request takes over what does not depend on the edit.
            job.run_for(budget_ms, &mut now_ms)
        };
        for reply in replies {
            self.receive_sweep(reply);
        }
        self.schedule_idle();
    }

    /// A reply from the engine: into the state, and the sweep's chart redrawn if it is current.
    pub(super) fn receive_sweep(&self, reply: SweepReply) {
        let Ok(mut page) = self.0.try_borrow_mut() else {
            return;
        };
        let page = &mut *page;
        if let SweepReply::Answer {
            revision,
            complete: true,
            ..
        }
        | SweepReply::Studied {
            revision,
            complete: true,
            ..
        } = &reply
        {
            page.sweeper.completed.push(*revision);
            let extra = page.sweeper.completed.len().saturating_sub(20);
            page.sweeper.completed.drain(..extra);
        }
        let t0 = now_ms();
        let redraw = crate::state::update(&mut page.app, crate::state::Msg::Swept(reply));
        if redraw.sweep {
            outputs::render_sweep(&page.app, &mut page.shown);
            page.sweeper.draws += 1;
        }
        let t1 = now_ms();
        let app = &page.app;
        let job = &app.sweep_job;
        let Some(status) = by_id("status") else {
            return;
        };
        let completed: Vec<String> = page.sweeper.completed.iter().map(u64::to_string).collect();
        let mut attrs = vec![
            ("data-sweep-discarded", job.discarded.to_string()),
            ("data-sweep-completed", joined(&completed, " ")),
            ("data-sweep-draws", page.sweeper.draws.to_string()),
        ];
        if redraw.sweep {
            attrs.push(("data-sweep-draw-ms", format!("{:.2}", t1 - t0)));
            if !job.running {
                attrs.push(("data-sweep-ms", format!("{:.1}", t1 - page.sweeper.sent_ms)));
            }
        }
        for (key, value) in attrs {
            let _ = status.set_attribute(key, &value);
        }
        outputs::set_sweep_status(app, t1 - page.sweeper.sent_ms > PROGRESS_AFTER_MS);
    }
}

fn set_engine_attr(engine: &Engine) {
    let name = match engine {
        Engine::Worker { .. } => "worker",
        Engine::Idle { .. } => "main thread",
        Engine::None => "none",
    };
    if let Some(status) = by_id("status") {
        let _ = status.set_attribute("data-sweep-engine", name);
    }
}
