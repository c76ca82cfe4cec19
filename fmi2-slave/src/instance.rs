//! One FMU instance: the FMI 2.0 co-simulation calling-sequence state machine, value access with
//! its checks, logging, and FMU state snapshots. Safe Rust; `ffi` converts C pointers to slices.

use std::path::PathBuf;

use crate::model::{Model, ModelError, Severity};
use crate::variable::{Causality, VarType, Variable};
use crate::{ModelInfo, Values};

/// fmi2Status.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// States of the FMI 2.0 co-simulation state machine (FMI 2.0 §4.2.4; stepInProgress never occurs:
/// fmi2DoStep is synchronous).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    fn code(self) -> u8 {
        self as u8
    }

    fn from_code(c: u8) -> Option<Phase> {
        use Phase::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .get(c as usize)
        .copied()
    }

    fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initializationMode",
            Phase::StepComplete => "stepComplete",
            Phase::StepFailed => "stepFailed",
            Phase::StepCanceled => "stepCanceled",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
            Phase::Fatal => "fatal",
        }
    }
}

/// Log categories, in the order of [`crate::xml::LOG_CATEGORIES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    StatusWarning = 0,
    StatusDiscard = 1,
    StatusError = 2,
    StatusFatal = 3,
    Calls = 4,
    All = 5,
}

/// Where log messages go (the ffi layer forwards them to the importer's callback).
pub type LogSink = Box<dyn Fn(Status, &str, &str)>;

use Phase as P;

/// Sets of phases in which a function may be called (FMI 2.0 table §4.2.4).
pub mod allowed {
    use super::Phase as P;
    pub const SET_DEBUG_LOGGING: &[P] = &[
        P::Instantiated,
        P::InitializationMode,
        P::StepComplete,
        P::StepFailed,
        P::StepCanceled,
        P::Terminated,
        P::Error,
    ];
    pub const SETUP_EXPERIMENT: &[P] = &[P::Instantiated];
    pub const ENTER_INIT: &[P] = &[P::Instantiated];
    pub const EXIT_INIT: &[P] = &[P::InitializationMode];
    pub const TERMINATE: &[P] = &[P::StepComplete, P::StepFailed, P::StepCanceled];
    pub const RESET: &[P] = SET_DEBUG_LOGGING;
    pub const GET: &[P] = &[
        P::InitializationMode,
        P::StepComplete,
        P::StepFailed,
        P::StepCanceled,
        P::Terminated,
        P::Error,
    ];
    pub const SET: &[P] = &[P::Instantiated, P::InitializationMode, P::StepComplete];
    pub const FMU_STATE: &[P] = SET_DEBUG_LOGGING;
    pub const DIRECTIONAL: &[P] = GET;
    pub const INPUT_DERIVATIVES: &[P] = SET;
    pub const OUTPUT_DERIVATIVES: &[P] = &[
        P::StepComplete,
        P::StepFailed,
        P::StepCanceled,
        P::Terminated,
        P::Error,
    ];
    pub const DO_STEP: &[P] = &[P::StepComplete];
    pub const CANCEL_STEP: &[P] = &[];
    pub const STATUS: &[P] = &[
        P::StepComplete,
        P::StepFailed,
        P::StepCanceled,
        P::Terminated,
    ];
}

/// An FMU state snapshot (what fmi2GetFMUstate returns a handle to).
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    phase: Phase,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    model_initialized: bool,
    dirty: bool,
    values: Values,
    model_bytes: Vec<u8>,
}

const MAGIC: &[u8; 8] = b"VDFMI2S1";

pub struct Instance<M: Model> {
    pub(crate) name: String,
    log_sink: Option<LogSink>,
    logging_on: bool,
    categories: [bool; 6],
    pub(crate) info: ModelInfo,
    guid: String,
    resources: Option<PathBuf>,
    pub(crate) phase: Phase,
    values: Values,
    model: M,
    model_initialized: bool,
    /// Values changed since the model last initialised (initialization mode only).
    dirty: bool,
    /// A value was set before fmi2EnterInitializationMode: the importer sets its parameters
    /// there, so they are checked on entering (parameters set in initialization mode are checked
    /// when the model is built).
    set_before_init: bool,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// Addresses of live snapshots owned by this instance (handles are checked against it).
    snapshots: Vec<usize>,
    /// Strings handed out by the last fmi2GetString (must outlive the call).
    pub(crate) c_strings: Vec<std::ffi::CString>,
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn severity_status(s: Severity) -> Status {
    match s {
        Severity::Discard => Status::Discard,
        Severity::Error => Status::Error,
        Severity::Fatal => Status::Fatal,
    }
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate after the ffi layer has decoded its arguments.
    pub fn new(
        name: &str,
        guid: &str,
        resources: Option<PathBuf>,
        logging_on: bool,
        log_sink: Option<LogSink>,
    ) -> Result<Self, String> {
        let fail = |msg: String| Err(msg);
        let info = match M::model_info(resources.as_deref()) {
            Ok(i) => i,
            Err(e) => return fail(format!("fmi2Instantiate: {}", e.message)),
        };
        if let Err(e) = info.check() {
            return fail(format!("fmi2Instantiate: inconsistent variable table: {e}"));
        }
        let my_guid = info.guid();
        if guid != my_guid {
            return fail(format!(
                "fmi2Instantiate: GUID '{guid}' does not match this FMU's GUID '{my_guid}' \
                 (modelDescription.xml and binary from different builds?)"
            ));
        }
        let model = match M::instantiate(&info, resources.as_deref()) {
            Ok(m) => m,
            Err(e) => return fail(format!("fmi2Instantiate: {}", e.message)),
        };
        let values = Values::from_info(&info);
        Ok(Instance {
            name: name.to_string(),
            log_sink,
            logging_on,
            categories: [logging_on; 6],
            info,
            guid: my_guid,
            resources,
            phase: P::Instantiated,
            values,
            model,
            model_initialized: false,
            dirty: true,
            set_before_init: false,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            snapshots: Vec::new(),
            c_strings: Vec::new(),
        })
    }

    // ---------------------------------------------------------------- logging

    pub fn log(&self, status: Status, category: Category, msg: &str) {
        let Some(sink) = &self.log_sink else { return };
        let always = status >= Status::Error;
        let enabled = self.logging_on
            && (self.categories[category as usize] || self.categories[Category::All as usize]);
        if always || enabled {
            let cat = crate::xml::LOG_CATEGORIES[category as usize].0;
            sink(status, cat, msg);
        }
    }

    /// Log an error and return `Status::Error` (the call has no effect).
    pub fn err(&self, msg: &str) -> Status {
        self.log(Status::Error, Category::StatusError, msg);
        Status::Error
    }

    pub fn log_call(&self, fname: &str) {
        if self.logging_on
            && (self.categories[Category::Calls as usize]
                || self.categories[Category::All as usize])
        {
            self.log(
                Status::Ok,
                Category::Calls,
                &format!("{fname} (state {})", self.phase.name()),
            );
        }
    }

    /// Record a model failure: log it and move to the phase its severity demands.
    fn model_failed(&mut self, fname: &str, e: ModelError) -> Status {
        let status = severity_status(e.severity);
        let (cat, phase) = match e.severity {
            Severity::Discard => (Category::StatusDiscard, P::StepFailed),
            Severity::Error => (Category::StatusError, P::Error),
            Severity::Fatal => (Category::StatusFatal, P::Fatal),
        };
        self.phase = phase;
        self.log(status, cat, &format!("{fname}: {}", e.message));
        status
    }

    /// Mark the instance fatal after a caught panic.
    pub fn panicked(&mut self, fname: &str, msg: &str) -> Status {
        self.phase = P::Fatal;
        self.log(
            Status::Fatal,
            Category::StatusFatal,
            &format!("{fname}: internal error (panic): {msg}"),
        );
        Status::Fatal
    }

    /// Is `fname` legal in the current phase? Logs and returns the status to return otherwise.
    pub fn check_phase(&self, fname: &str, allowed: &[Phase]) -> Result<(), Status> {
        if allowed.contains(&self.phase) {
            return Ok(());
        }
        if self.phase == P::Fatal {
            self.log(
                Status::Fatal,
                Category::StatusFatal,
                &format!("{fname}: the instance is in the fatal state; only fmi2FreeInstance is possible"),
            );
            return Err(Status::Fatal);
        }
        let names: Vec<&str> = allowed.iter().map(|p| p.name()).collect();
        let expected = if names.is_empty() {
            "never (no asynchronous step is ever in progress)".to_string()
        } else {
            names.join(", ")
        };
        Err(self.err(&format!(
            "{fname}: illegal call sequence: called in state {}, allowed in: {expected}",
            self.phase.name()
        )))
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn values(&self) -> &Values {
        &self.values
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    // ---------------------------------------------------------------- lifecycle

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        if let Err(s) = self.check_phase("fmi2SetDebugLogging", allowed::SET_DEBUG_LOGGING) {
            return s;
        }
        let mut idx = Vec::with_capacity(categories.len());
        for c in categories {
            match crate::xml::LOG_CATEGORIES.iter().position(|(n, _)| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let known: Vec<&str> =
                        crate::xml::LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return self.err(&format!(
                        "fmi2SetDebugLogging: unknown log category '{c}' (declared: {})",
                        known.join(", ")
                    ));
                }
            }
        }
        self.logging_on = on || self.categories.iter().any(|&c| c);
        if idx.is_empty() {
            self.categories = [on; 6];
        } else {
            for i in idx {
                self.categories[i] = on;
            }
        }
        self.logging_on = self.categories.iter().any(|&c| c);
        Status::Ok
    }

    pub fn setup_experiment(
        &mut self,
        _tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Err(s) = self.check_phase("fmi2SetupExperiment", allowed::SETUP_EXPERIMENT) {
            return s;
        }
        if !start.is_finite() {
            return self.err(&format!(
                "fmi2SetupExperiment: startTime {start} is not finite"
            ));
        }
        if let Some(t1) = stop {
            if !(t1.is_finite() && t1 >= start) {
                return self.err(&format!(
                    "fmi2SetupExperiment: stopTime {t1} must be finite and >= startTime {start}"
                ));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.last_successful_time = start;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check_phase("fmi2EnterInitializationMode", allowed::ENTER_INIT) {
            return s;
        }
        let checked = if self.set_before_init {
            self.model.check_parameters(&self.values)
        } else {
            Ok(())
        };
        if let Err(mut e) = checked {
            // A rejected parameter is never a discarded step: at least an error.
            if e.severity == Severity::Discard {
                e.severity = Severity::Error;
            }
            return self.model_failed("fmi2EnterInitializationMode", e);
        }
        self.phase = P::InitializationMode;
        self.time = self.start_time;
        Status::Ok
    }

    /// The first Real output the model left non-finite, if any (NaN never leaves the FMU silently).
    fn non_finite_output(&self) -> Option<(&str, f64)> {
        self.info
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.ty == VarType::Real && v.causality == Causality::Output)
            .map(|(i, v)| (v.name.as_str(), self.values.real[i]))
            .find(|(_, x)| !x.is_finite())
    }

    /// (Re)build the model from the current values if they changed.
    fn ensure_initialized(&mut self, fname: &str) -> Status {
        if self.model_initialized && !self.dirty {
            return Status::Ok;
        }
        match self.model.initialize(self.start_time, &mut self.values) {
            Ok(()) => {
                if let Some((name, x)) = self.non_finite_output() {
                    let msg = format!("the model computed {name} = {x} from these parameters");
                    return self.model_failed(fname, ModelError::error(msg));
                }
                self.model_initialized = true;
                self.dirty = false;
                Status::Ok
            }
            Err(e) => self.model_failed(fname, e),
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        let f = "fmi2ExitInitializationMode";
        if let Err(s) = self.check_phase(f, allowed::EXIT_INIT) {
            return s;
        }
        let s = self.ensure_initialized(f);
        if s != Status::Ok {
            return s;
        }
        self.phase = P::StepComplete;
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check_phase("fmi2Terminate", allowed::TERMINATE) {
            return s;
        }
        self.phase = P::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        let f = "fmi2Reset";
        if let Err(s) = self.check_phase(f, allowed::RESET) {
            return s;
        }
        match M::instantiate(&self.info, self.resources.as_deref()) {
            Ok(m) => self.model = m,
            Err(e) => return self.model_failed(f, e),
        }
        self.values = Values::from_info(&self.info);
        self.phase = P::Instantiated;
        self.model_initialized = false;
        self.dirty = true;
        self.set_before_init = false;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.last_successful_time = 0.0;
        Status::Ok
    }

    // ---------------------------------------------------------------- values

    fn lookup(&self, fname: &str, vr: u32, ty: VarType) -> Result<&Variable, Status> {
        match self.info.variable(vr) {
            None => Err(self.err(&format!(
                "{fname}: unknown value reference {vr} (this FMU has {} variables, vr 0..{})",
                self.info.variables.len(),
                self.info.variables.len().saturating_sub(1)
            ))),
            Some(v) if v.ty != ty => Err(self.err(&format!(
                "{fname}: value reference {vr} is '{}' of type {}, not {}",
                v.name,
                type_name(v.ty),
                type_name(ty)
            ))),
            Some(v) => Ok(v),
        }
    }

    /// Checks shared by all fmi2Get*: phase, vrs, types; lazily initialises in initialization mode.
    fn prepare_get(&mut self, fname: &str, vrs: &[u32], ty: VarType) -> Status {
        if let Err(s) = self.check_phase(fname, allowed::GET) {
            return s;
        }
        let mut needs_model = false;
        for &vr in vrs {
            match self.lookup(fname, vr, ty) {
                Ok(v) => {
                    needs_model |= matches!(
                        v.causality,
                        Causality::Output | Causality::Local | Causality::CalculatedParameter
                    )
                }
                Err(s) => return s,
            }
        }
        if needs_model && self.phase == P::InitializationMode {
            return self.ensure_initialized(fname);
        }
        Status::Ok
    }

    fn prepare_set(&self, fname: &str, vrs: &[u32], ty: VarType) -> Status {
        if let Err(s) = self.check_phase(fname, allowed::SET) {
            return s;
        }
        for &vr in vrs {
            match self.lookup(fname, vr, ty) {
                Ok(v) if !v.settable_in(self.phase) => {
                    return self.err(&format!(
                        "{fname}: variable '{}' (vr {vr}, causality {:?}, variability {:?}) cannot be set in state {}",
                        v.name,
                        v.causality,
                        v.variability,
                        self.phase.name()
                    ))
                }
                Ok(_) => {}
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    fn after_set(&mut self) {
        if matches!(self.phase, P::Instantiated | P::InitializationMode) {
            self.dirty = true;
        }
        if self.phase == P::Instantiated {
            self.set_before_init = true;
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let s = self.prepare_get("fmi2GetReal", vrs, VarType::Real);
        if s > Status::Warning {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.real(vr);
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        let s = self.prepare_get("fmi2GetInteger", vrs, VarType::Integer);
        if s > Status::Warning {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.integer(vr);
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        let s = self.prepare_get("fmi2GetBoolean", vrs, VarType::Boolean);
        if s > Status::Warning {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.boolean(vr);
        }
        Status::Ok
    }

    /// Strings stay owned by the instance (valid until the next call that changes them).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<&str>, Status> {
        let s = self.prepare_get("fmi2GetString", vrs, VarType::String);
        if s > Status::Warning {
            return Err(s);
        }
        Ok(vrs.iter().map(|&vr| self.values.string(vr)).collect())
    }

    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let f = "fmi2SetReal";
        let s = self.prepare_set(f, vrs, VarType::Real);
        if s != Status::Ok {
            return s;
        }
        if let Some((vr, x)) = vrs.iter().zip(vals).find(|(_, x)| !x.is_finite()) {
            let name = &self.info.variables[*vr as usize].name;
            return self.err(&format!(
                "{f}: value {x} for '{name}' (vr {vr}) is not finite"
            ));
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_real(vr, x);
        }
        self.after_set();
        Status::Ok
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        let s = self.prepare_set("fmi2SetInteger", vrs, VarType::Integer);
        if s != Status::Ok {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_integer(vr, x);
        }
        self.after_set();
        Status::Ok
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Status {
        let s = self.prepare_set("fmi2SetBoolean", vrs, VarType::Boolean);
        if s != Status::Ok {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.set_boolean(vr, x);
        }
        self.after_set();
        Status::Ok
    }

    pub fn set_string(&mut self, vrs: &[u32], vals: &[&str]) -> Status {
        let s = self.prepare_set("fmi2SetString", vrs, VarType::String);
        if s != Status::Ok {
            return s;
        }
        for (&vr, x) in vrs.iter().zip(vals) {
            self.values.set_string(vr, x);
        }
        self.after_set();
        Status::Ok
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        vals: &[f64],
    ) -> Status {
        let f = "fmi2SetRealInputDerivatives";
        if let Err(s) = self.check_phase(f, allowed::INPUT_DERIVATIVES) {
            return s;
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let v = match self.lookup(f, vr, VarType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if v.causality != Causality::Input {
                return self.err(&format!("{f}: '{}' (vr {vr}) is not an input", v.name));
            }
            if order != 1 {
                return self.err(&format!(
                    "{f}: order {order} for '{}' not supported (only order 1: linear interpolation)",
                    v.name
                ));
            }
            if !x.is_finite() {
                return self.err(&format!(
                    "{f}: derivative {x} for '{}' is not finite",
                    v.name
                ));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.values.real_der[vr as usize] = x;
        }
        Status::Ok
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        let f = "fmi2GetRealOutputDerivatives";
        if let Err(s) = self.check_phase(f, allowed::OUTPUT_DERIVATIVES) {
            return s;
        }
        let max = self.info.max_output_derivative_order as i32;
        let mut tmp = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = match self.lookup(f, vr, VarType::Real) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if v.causality != Causality::Output {
                return self.err(&format!("{f}: '{}' (vr {vr}) is not an output", v.name));
            }
            if order < 1 || order > max {
                return self.err(&format!(
                    "{f}: order {order} for '{}' outside 1..={max} (maxOutputDerivativeOrder)",
                    v.name
                ));
            }
            match self.model.output_derivative(vr, order, &self.values) {
                Some(d) => tmp.push(d),
                None => {
                    let name = v.name.clone();
                    return self.err(&format!(
                        "{f}: the model provides no derivative of order {order} for '{name}'"
                    ));
                }
            }
        }
        out.copy_from_slice(&tmp);
        Status::Ok
    }

    pub fn get_directional_derivative(&mut self) -> Status {
        let f = "fmi2GetDirectionalDerivative";
        if let Err(s) = self.check_phase(f, allowed::DIRECTIONAL) {
            return s;
        }
        self.err(&format!(
            "{f}: not provided by this FMU (providesDirectionalDerivative=\"false\")"
        ))
    }

    // ---------------------------------------------------------------- stepping

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        let f = "fmi2DoStep";
        if let Err(s) = self.check_phase(f, allowed::DO_STEP) {
            return s;
        }
        if !t.is_finite() || !h.is_finite() {
            return self.err(&format!(
                "{f}: currentCommunicationPoint {t} or step {h} not finite"
            ));
        }
        if h <= 0.0 {
            return self.err(&format!("{f}: communicationStepSize {h} must be > 0"));
        }
        // Masters accumulate time differently (t += h or t = n h): allow rounding-level mismatch.
        let tol = 1e-9 * self.time.abs().max(h).max(1.0);
        if (t - self.time).abs() > tol {
            return self.err(&format!(
                "{f}: currentCommunicationPoint {t} is not the FMU's current time {} \
                 (roll back with fmi2SetFMUstate to step from an earlier time)",
                self.time
            ));
        }
        if let Some(t1) = self.stop_time {
            if t + h > t1 + tol {
                return self.err(&format!("{f}: step to {} goes past stopTime {t1}", t + h));
            }
        }
        let result = self.model.do_step(t, h, &mut self.values);
        self.values.clear_derivatives();
        let result = result.and_then(|()| match self.non_finite_output() {
            // Rejected, not fatal: a smaller step from a restored state may succeed.
            Some((name, x)) => Err(ModelError::discard(format!(
                "the step to {} gave {name} = {x}; step rejected",
                t + h
            ))),
            None => Ok(()),
        });
        match result {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                Status::Ok
            }
            Err(e) => self.model_failed(f, e),
        }
    }

    pub fn cancel_step(&mut self) -> Status {
        match self.check_phase("fmi2CancelStep", allowed::CANCEL_STEP) {
            Err(s) => s,
            Ok(()) => Status::Ok,
        }
    }

    pub fn status_check(&self, fname: &str) -> Result<(), Status> {
        self.check_phase(fname, allowed::STATUS)
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    // ---------------------------------------------------------------- FMU state

    fn snapshot(&self) -> Snapshot {
        let mut snap = Snapshot {
            phase: self.phase,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            model_initialized: false,
            dirty: self.dirty,
            values: Values::default(),
            model_bytes: Vec::new(),
        };
        self.snapshot_into(&mut snap);
        snap
    }

    /// Overwrite `snap` with the current state, reusing its buffers: the master of an implicit
    /// scheme saves a state at every step.
    fn snapshot_into(&self, snap: &mut Snapshot) {
        // A model built from values that have changed since (initialization mode) is stale: the
        // snapshot keeps the values only, and the model is rebuilt from them when needed.
        let model_current = self.model_initialized && !self.dirty;
        snap.model_bytes.clear();
        if model_current {
            self.model.save_state(&mut snap.model_bytes);
        }
        snap.phase = self.phase;
        snap.time = self.time;
        snap.start_time = self.start_time;
        snap.stop_time = self.stop_time;
        snap.last_successful_time = self.last_successful_time;
        snap.model_initialized = model_current;
        snap.dirty = self.dirty;
        snap.values.clone_from(&self.values);
    }

    pub fn owns(&self, handle: *mut Snapshot) -> bool {
        !handle.is_null() && self.snapshots.contains(&(handle as usize))
    }

    /// The snapshot behind a handle, if it is a live one of this instance. It is borrowed apart
    /// from `self`: it lives in its own allocation and is freed only by fmi2FreeFMUstate, which
    /// cannot run while it is borrowed (the FMI functions of one instance are not called
    /// concurrently), so a restore can read it while it writes the instance.
    fn live_snapshot<'a>(&self, handle: *mut Snapshot) -> Option<&'a Snapshot> {
        // SAFETY: owned addresses come from Box::into_raw and are removed from the list when freed.
        self.owns(handle).then(|| unsafe { &*handle })
    }

    /// fmi2GetFMUstate: a new handle when `*handle` is null, else the given (owned) one is updated.
    pub fn get_fmu_state(&mut self, handle: &mut *mut Snapshot) -> Status {
        let f = "fmi2GetFMUstate";
        if let Err(s) = self.check_phase(f, allowed::FMU_STATE) {
            return s;
        }
        if self.owns(*handle) {
            // SAFETY: the address is one of ours (created by Box::into_raw, not yet freed); the
            // snapshot lives in its own allocation, apart from the instance.
            let snap = unsafe { &mut **handle };
            self.snapshot_into(snap);
            return Status::Ok;
        }
        let snap = self.snapshot();
        self.store_snapshot(f, handle, snap)
    }

    fn store_snapshot(&mut self, f: &str, handle: &mut *mut Snapshot, snap: Snapshot) -> Status {
        if handle.is_null() {
            let p = Box::into_raw(Box::new(snap));
            self.snapshots.push(p as usize);
            *handle = p;
            Status::Ok
        } else if self.owns(*handle) {
            // SAFETY: the address is one of ours (created by Box::into_raw, not yet freed).
            unsafe { **handle = snap };
            Status::Ok
        } else {
            self.err(&format!(
                "{f}: FMU state handle {:p} is not null and not a live state of this instance",
                *handle
            ))
        }
    }

    pub fn set_fmu_state(&mut self, handle: *mut Snapshot) -> Status {
        let f = "fmi2SetFMUstate";
        if let Err(s) = self.check_phase(f, allowed::FMU_STATE) {
            return s;
        }
        let Some(snap) = self.live_snapshot(handle) else {
            return self.err(&format!(
                "{f}: FMU state handle {handle:p} is not a live state of this instance"
            ));
        };
        self.restore(f, snap)
    }

    fn restore(&mut self, f: &str, snap: &Snapshot) -> Status {
        if snap.values.len() != self.info.variables.len() {
            return self.err(&format!(
                "{f}: the FMU state belongs to another variable table"
            ));
        }
        if snap.model_initialized {
            if let Err(e) = self.model.restore_state(&snap.model_bytes, &snap.values) {
                return self.model_failed(f, e);
            }
        } else {
            match M::instantiate(&self.info, self.resources.as_deref()) {
                Ok(m) => self.model = m,
                Err(e) => return self.model_failed(f, e),
            }
        }
        self.phase = snap.phase;
        self.time = snap.time;
        self.start_time = snap.start_time;
        self.stop_time = snap.stop_time;
        self.last_successful_time = snap.last_successful_time;
        self.model_initialized = snap.model_initialized;
        self.dirty = snap.dirty || !snap.model_initialized;
        self.values.clone_from(&snap.values);
        Status::Ok
    }

    pub fn free_fmu_state(&mut self, handle: &mut *mut Snapshot) -> Status {
        if handle.is_null() {
            return Status::Ok;
        }
        if !self.owns(*handle) {
            return self.err(&format!(
                "fmi2FreeFMUstate: FMU state handle {:p} is not a live state of this instance",
                *handle
            ));
        }
        self.snapshots.retain(|&a| a != *handle as usize);
        // SAFETY: owned live snapshot, removed from the list so it cannot be freed twice.
        drop(unsafe { Box::from_raw(*handle) });
        *handle = std::ptr::null_mut();
        Status::Ok
    }

    pub fn serialize_state(&self, f: &str, handle: *mut Snapshot) -> Result<Vec<u8>, Status> {
        self.check_phase(f, allowed::FMU_STATE)?;
        let Some(snap) = self.live_snapshot(handle) else {
            return Err(self.err(&format!(
                "{f}: FMU state handle {handle:p} is not a live state of this instance"
            )));
        };
        use crate::bytes::*;
        let mut out = Vec::new();
        out.extend_from_slice(MAGIC);
        put_str(&mut out, &self.guid);
        put_u8(&mut out, snap.phase.code());
        put_f64(&mut out, snap.time);
        put_f64(&mut out, snap.start_time);
        put_u8(&mut out, snap.stop_time.is_some() as u8);
        put_f64(&mut out, snap.stop_time.unwrap_or(0.0));
        put_f64(&mut out, snap.last_successful_time);
        put_u8(&mut out, snap.model_initialized as u8);
        put_u8(&mut out, snap.dirty as u8);
        snap.values.write(&mut out);
        put_bytes(&mut out, &snap.model_bytes);
        Ok(out)
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], handle: &mut *mut Snapshot) -> Status {
        let f = "fmi2DeSerializeFMUstate";
        if let Err(s) = self.check_phase(f, allowed::FMU_STATE) {
            return s;
        }
        match self.parse_state(bytes) {
            Ok(snap) => self.store_snapshot(f, handle, snap),
            Err(e) => self.err(&format!("{f}: {}", e.message)),
        }
    }

    fn parse_state(&self, bytes: &[u8]) -> Result<Snapshot, ModelError> {
        let mut r = crate::bytes::Reader::new(bytes);
        if r.take(MAGIC.len()).ok() != Some(&MAGIC[..]) {
            return Err(ModelError::error(
                "not a serialized FMU state of this layer (bad magic)",
            ));
        }
        let guid = r.string()?;
        if guid != self.guid {
            return Err(ModelError::error(format!(
                "serialized FMU state is of FMU {guid}, this is {}",
                self.guid
            )));
        }
        let phase = Phase::from_code(r.u8()?)
            .ok_or_else(|| ModelError::error("serialized FMU state: bad state code"))?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let has_stop = r.u8()? != 0;
        let stop = r.f64()?;
        let last_successful_time = r.f64()?;
        let model_initialized = r.u8()? != 0;
        let dirty = r.u8()? != 0;
        let values = Values::read(&mut r)?;
        if values.len() != self.info.variables.len() {
            return Err(ModelError::error(
                "serialized FMU state: wrong number of variables",
            ));
        }
        let model_bytes = r.bytes()?.to_vec();
        r.finish()?;
        Ok(Snapshot {
            phase,
            time,
            start_time,
            stop_time: has_stop.then_some(stop),
            last_successful_time,
            model_initialized,
            dirty,
            values,
            model_bytes,
        })
    }
}

impl<M: Model> Drop for Instance<M> {
    fn drop(&mut self) {
        for a in self.snapshots.drain(..) {
            // SAFETY: every address in the list is a live Box<Snapshot> we created.
            drop(unsafe { Box::from_raw(a as *mut Snapshot) });
        }
    }
}
