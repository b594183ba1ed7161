//! The worker thread's side: this same wasm module, started in a Web Worker, runs the sweep requests the page posts, a slice at a time, and posts the replies back.
//!
//! The page starts the worker with a small module script (`dom/sweeper.rs`) that imports this
//! module's JS glue, instantiates it with the page's own compiled `WebAssembly.Module`, and hands
//! every message to [`SweepWorker::receive`]. Between slices the worker yields to its event loop
//! (a `MessageChannel` message, which browsers do not delay as they do nested timers), so a newer
//! request is read within a slice and replaces the older one: the older is abandoned between two
//! points, never finished.

use crate::packed::Packed;
use crate::sweep_job::{SweepReply, SweepRequest, SweepRun};
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageChannel, MessagePort};

/// How long (ms) the worker computes before it reads newer requests: the longest a superseded
/// sweep goes on.
const SLICE_MS: f64 = 4.0;

/// The worker's state: the run under way and the port that wakes it for the next slice.
struct Inner {
    run: Option<SweepRun>,
    wake: MessagePort,
    scheduled: bool,
}

/// The sweep engine of a worker thread (created once by the worker's script).
#[wasm_bindgen]
pub struct SweepWorker {
    inner: Rc<RefCell<Inner>>,
    _slice: Closure<dyn FnMut()>,
}

#[wasm_bindgen]
impl SweepWorker {
    /// The engine, idle.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Result<SweepWorker, JsValue> {
        std::panic::set_hook(Box::new(|info| {
            web_sys::console::error_1(&JsValue::from_str(&info.to_string()));
        }));
        let channel = MessageChannel::new()?;
        let inner = Rc::new(RefCell::new(Inner {
            run: None,
            wake: channel.port2(),
            scheduled: false,
        }));
        let for_slice = inner.clone();
        let slice = Closure::<dyn FnMut()>::new(move || slice(&for_slice));
        channel
            .port1()
            .set_onmessage(Some(slice.as_ref().unchecked_ref()));
        Ok(SweepWorker {
            inner,
            _slice: slice,
        })
    }

    /// A request from the page: it replaces whatever was running.
    pub fn receive(&self, data: JsValue) {
        let mut inner = self.inner.borrow_mut();
        let older = inner.run.take();
        let request = Packed::from_js(&data).and_then(SweepRequest::unpack);
        match request {
            Some(request) => match SweepRun::start(&request) {
                Ok(mut run) => {
                    if let (Some(run), Some(older)) = (run.as_mut(), older) {
                        run.carry_over(older);
                    }
                    inner.run = run;
                }
                Err(reply) => post(&reply),
            },
            None => post(&SweepReply::Failed {
                revision: 0,
                message: "the page's request could not be read".into(),
            }),
        }
        if inner.run.is_some() {
            schedule(&mut inner);
        }
    }
}

fn scope() -> DedicatedWorkerGlobalScope {
    js_sys::global().unchecked_into()
}

fn now_ms() -> f64 {
    scope().performance().map(|p| p.now()).unwrap_or(0.0)
}

fn post(reply: &SweepReply) {
    let _ = scope().post_message(&reply.pack().to_js());
}

fn schedule(inner: &mut Inner) {
    if !inner.scheduled {
        inner.scheduled = inner.wake.post_message(&JsValue::NULL).is_ok();
    }
}

/// One slice of the run under way; the next is scheduled after any message already waiting.
fn slice(inner: &Rc<RefCell<Inner>>) {
    let mut inner = inner.borrow_mut();
    inner.scheduled = false;
    let Some(run) = inner.run.as_mut() else {
        return;
    };
    for reply in run.run_for(SLICE_MS, &mut now_ms) {
        post(&reply);
    }
    // A run done is kept (not scheduled again): the next request takes over what does not
    // depend on the edit (`SweepRun::carry_over`).
    if !run.done() {
        schedule(&mut inner);
    }
}
