//! Dense networks to ONNX and back: written with the protobuf types tract-onnx ships
//! (`tract_onnx::pb`, encoded with prost), run with tract.
//!
//! The graph is what PyTorch exports for a stack of `nn.Linear` + `nn.ReLU`: `Gemm(transB = 1)`
//! with `[out, in]` weights, `Relu` between, a symbolic batch dimension.

use prost::Message;
use std::path::Path;
use tract_onnx::pb;

/// One dense layer: weights `[out][in]` (PyTorch's layout) and biases `[out]`.
pub type DenseLayer = (Vec<Vec<f32>>, Vec<f32>);

/// Why a model could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum OnnxError {
    /// File system.
    #[error("{path}: {message}")]
    Io {
        /// File.
        path: String,
        /// What happened.
        message: String,
    },
    /// Not a model of the expected convention.
    #[error("{path}: {message}")]
    Convention {
        /// File.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// tract refused it.
    #[error("{path}: tract: {message}")]
    Tract {
        /// File.
        path: String,
        /// tract's error.
        message: String,
    },
}

fn value_info(name: &str, width: usize) -> pb::ValueInfoProto {
    use pb::tensor_shape_proto::{dimension::Value, Dimension};
    let dim = |v: Value| Dimension { denotation: String::new(), value: Some(v) };
    pb::ValueInfoProto {
        name: name.into(),
        r#type: Some(pb::TypeProto {
            denotation: String::new(),
            value: Some(pb::type_proto::Value::TensorType(pb::type_proto::Tensor {
                elem_type: pb::tensor_proto::DataType::Float as i32,
                shape: Some(pb::TensorShapeProto {
                    dim: vec![dim(Value::DimParam("batch".into())), dim(Value::DimValue(width as i64))],
                }),
            })),
        }),
        doc_string: String::new(),
    }
}

fn tensor(name: &str, dims: &[usize], data: Vec<f32>) -> pb::TensorProto {
    pb::TensorProto {
        dims: dims.iter().map(|d| *d as i64).collect(),
        data_type: pb::tensor_proto::DataType::Float as i32,
        float_data: data,
        name: name.into(),
        ..Default::default()
    }
}

/// The nodes and initialisers of a dense ReLU network `layers` (input first), `input` to `output`.
fn dense_nodes(layers: &[DenseLayer], input: &str, output: &str) -> (Vec<pb::NodeProto>, Vec<pb::TensorProto>) {
    let mut nodes = Vec::new();
    let mut inits = Vec::new();
    let mut x = input.to_string();
    for (i, (w, b)) in layers.iter().enumerate() {
        let (out_dim, in_dim) = (w.len(), w.first().map_or(0, Vec::len));
        inits.push(tensor(&format!("w{i}"), &[out_dim, in_dim], w.iter().flatten().copied().collect()));
        inits.push(tensor(&format!("b{i}"), &[out_dim], b.clone()));
        let last = i + 1 == layers.len();
        let y = if last { output.to_string() } else { format!("gemm{i}") };
        nodes.push(pb::NodeProto {
            input: vec![x.clone(), format!("w{i}"), format!("b{i}")],
            output: vec![y.clone()],
            name: format!("linear{i}"),
            op_type: "Gemm".into(),
            attribute: vec![int_attribute("transB", 1)],
            ..Default::default()
        });
        x = y;
        if !last {
            let r = format!("relu{i}");
            nodes.push(node("Relu", &r, &[&x], &[]));
            x = r;
        }
    }
    (nodes, inits)
}

fn int_attribute(name: &str, value: i64) -> pb::AttributeProto {
    pb::AttributeProto {
        name: name.into(),
        i: value,
        r#type: pb::attribute_proto::AttributeType::Int as i32,
        ..Default::default()
    }
}

fn node(op: &str, output: &str, inputs: &[&str], attribute: &[pb::AttributeProto]) -> pb::NodeProto {
    pb::NodeProto {
        input: inputs.iter().map(|s| s.to_string()).collect(),
        output: vec![output.into()],
        name: output.into(),
        op_type: op.into(),
        attribute: attribute.to_vec(),
        ..Default::default()
    }
}

fn model_bytes(
    nodes: Vec<pb::NodeProto>,
    inits: Vec<pb::TensorProto>,
    (input, in_w): (&str, usize),
    (output, out_w): (&str, usize),
    metadata: &[(&str, String)],
) -> Vec<u8> {
    let model = pb::ModelProto {
        ir_version: 8,
        opset_import: vec![pb::OperatorSetIdProto { domain: String::new(), version: 13 }],
        producer_name: "twinsync".into(),
        producer_version: env!("CARGO_PKG_VERSION").into(),
        graph: Some(pb::GraphProto {
            node: nodes,
            name: "twinsync-dense".into(),
            initializer: inits,
            input: vec![value_info(input, in_w)],
            output: vec![value_info(output, out_w)],
            ..Default::default()
        }),
        metadata_props: metadata
            .iter()
            .map(|(k, v)| pb::StringStringEntryProto { key: (*k).into(), value: v.clone() })
            .collect(),
        ..Default::default()
    };
    model.encode_to_vec()
}

fn widths(layers: &[DenseLayer]) -> (usize, usize) {
    (layers.first().and_then(|l| l.0.first()).map_or(0, Vec::len), layers.last().map_or(0, |l| l.1.len()))
}

/// The ONNX bytes of a dense ReLU network `layers` (input first) from `input` to `output`, with
/// `metadata` as the model's metadata properties.
pub fn dense_to_onnx(layers: &[DenseLayer], input: &str, output: &str, metadata: &[(&str, String)]) -> Vec<u8> {
    let (nodes, inits) = dense_nodes(layers, input, output);
    let (in_w, out_w) = widths(layers);
    model_bytes(nodes, inits, (input, in_w), (output, out_w), metadata)
}

/// The ONNX bytes of a KC-TD3 actor: the dense ReLU network, then the action head — tanh on the
/// first output (the segment length, in [-1, 1]) and a sigmoid on the second (the share n/W, in
/// [0, 1]) — concatenated into `action` `[batch, 2]`. Input `state` `[batch, state_dim]`.
pub fn actor_to_onnx(layers: &[DenseLayer], metadata: &[(&str, String)]) -> Vec<u8> {
    let (mut nodes, mut inits) = dense_nodes(layers, "state", "raw");
    let ints = |name: &str, v: i64| pb::TensorProto {
        dims: vec![1],
        data_type: pb::tensor_proto::DataType::Int64 as i32,
        int64_data: vec![v],
        name: name.into(),
        ..Default::default()
    };
    inits.extend([ints("zero", 0), ints("one", 1), ints("two", 2)]);
    nodes.push(node("Slice", "raw_w", &["raw", "zero", "one", "one"], &[]));
    nodes.push(node("Slice", "raw_share", &["raw", "one", "two", "one"], &[]));
    nodes.push(node("Tanh", "w", &["raw_w"], &[]));
    nodes.push(node("Sigmoid", "share", &["raw_share"], &[]));
    nodes.push(node("Concat", "action", &["w", "share"], &[int_attribute("axis", 1)]));
    let (in_w, _) = widths(layers);
    model_bytes(nodes, inits, ("state", in_w), ("action", 2), metadata)
}

/// Writes [`dense_to_onnx`] to `path`.
pub fn write_dense(
    path: &Path,
    layers: &[DenseLayer],
    input: &str,
    output: &str,
    metadata: &[(&str, String)],
) -> Result<(), OnnxError> {
    std::fs::write(path, dense_to_onnx(layers, input, output, metadata))
        .map_err(|e| OnnxError::Io { path: path.display().to_string(), message: e.to_string() })
}

/// What the file says about its interface: input and output widths and metadata.
#[derive(Debug, Clone, PartialEq)]
pub struct Interface {
    /// Width of the (only) input, after the batch dimension.
    pub input_width: usize,
    /// Width of the first output.
    pub output_width: usize,
    /// Metadata properties.
    pub metadata: Vec<(String, String)>,
}

fn width_of(v: &pb::ValueInfoProto) -> Option<usize> {
    let pb::type_proto::Value::TensorType(t) = v.r#type.as_ref()?.value.as_ref()?;
    let dims = &t.shape.as_ref()?.dim;
    match dims.get(1)?.value.as_ref()? {
        pb::tensor_shape_proto::dimension::Value::DimValue(d) if *d > 0 && dims.len() == 2 => Some(*d as usize),
        _ => None,
    }
}

/// Reads the interface of an ONNX file: one input `[batch, n]`, an output `[batch, m]`.
pub fn interface(path: &Path) -> Result<Interface, OnnxError> {
    let p = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| OnnxError::Io { path: p.clone(), message: e.to_string() })?;
    let model = pb::ModelProto::decode(bytes.as_slice())
        .map_err(|e| OnnxError::Convention { path: p.clone(), message: format!("not an ONNX model: {e}") })?;
    let graph =
        model.graph.as_ref().ok_or_else(|| OnnxError::Convention { path: p.clone(), message: "no graph".into() })?;
    let initialisers: Vec<&str> = graph.initializer.iter().map(|t| t.name.as_str()).collect();
    let inputs: Vec<&pb::ValueInfoProto> =
        graph.input.iter().filter(|i| !initialisers.contains(&i.name.as_str())).collect();
    let bad = |m: &str| OnnxError::Convention { path: p.clone(), message: m.to_string() };
    // every output must be something the graph has (an input, an initialiser, a node's input or
    // output): tract-onnx 0.23 indexes its name map with the output's name and panics otherwise
    // (fuzz find 10, onnx_model)
    let known = |name: &str| {
        graph.input.iter().any(|i| i.name == name)
            || initialisers.contains(&name)
            || graph.node.iter().any(|n| n.output.iter().chain(&n.input).any(|o| o == name))
    };
    if let Some(o) = graph.output.iter().find(|o| !known(&o.name)) {
        return Err(bad(&format!("the graph's output `{}` is made by no node", o.name)));
    }
    let [input] = inputs.as_slice() else { return Err(bad("expected exactly one input")) };
    let input_width = width_of(input).ok_or_else(|| bad("the input must be float [batch, n] with n fixed"))?;
    let output_width = graph
        .output
        .first()
        .and_then(width_of)
        .ok_or_else(|| bad("the output must be float [batch, m] with m fixed"))?;
    Ok(Interface {
        input_width,
        output_width,
        metadata: model.metadata_props.iter().map(|e| (e.key.clone(), e.value.clone())).collect(),
    })
}

/// The rows a plan for `batch` rows is best made for: a multiple of 8, the width of the matrix
/// tiles tract's x86-64 kernels compute (16 x 8 on this machine's AVX-512). The twin's 7 joints
/// as 7 rows leave every tile a border tile, stored through a slower path; padded to 8 the same
/// call took 12.0-12.8 us against 14.6-15.6 (predictor-bench, 2026-12-21, both in one run).
pub fn padded_rows(batch: usize) -> usize {
    batch.next_multiple_of(8)
}

/// A loaded model, optimised by tract for a fixed batch.
pub type Plan = std::sync::Arc<tract_onnx::prelude::TypedRunnableModel>;

/// Loads `path` into tract for inputs of `[batch, input_width]`.
pub fn load(path: &Path, batch: usize, input_width: usize) -> Result<Plan, OnnxError> {
    use tract_onnx::prelude::*;
    let p = path.display().to_string();
    let t = |e: TractError| OnnxError::Tract { path: p.clone(), message: format!("{e:#}") };
    let model = tract_onnx::onnx()
        .model_for_path(path)
        .map_err(t)?
        .with_input_fact(0, f32::fact([batch, input_width]).into())
        .map_err(t)?
        .into_optimized()
        .map_err(t)?
        .into_runnable()
        .map_err(t)?;
    Ok(model)
}

/// A plan with its run state and its input tensor kept between calls: tract's per-run state (one
/// entry per node) is built once, not at every call as `SimplePlan::run` does, and the input is
/// filled in place instead of moved in from a new `Vec`. A clone is an independent runner of the
/// same plan (each twin session has its own). The state sits in a mutex only so that a runner
/// can be shared read-only between the evaluation's threads (tract's op states are not `Sync`);
/// a run takes `&mut self` and reaches it without locking (`Mutex::get_mut`).
pub struct Runner {
    state: std::sync::Mutex<(tract_onnx::prelude::TypedSimpleState, std::sync::Arc<tract_onnx::prelude::Tensor>)>,
    len: usize,
    rows: usize,
    plan_rows: usize,
}

impl Clone for Runner {
    fn clone(&self) -> Self {
        let guard = self.state.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let (state, input) = &*guard;
        // a new input tensor: the clone must not share the buffer it fills
        Self {
            state: std::sync::Mutex::new((state.clone(), std::sync::Arc::new((**input).clone()))),
            len: self.len,
            rows: self.rows,
            plan_rows: self.plan_rows,
        }
    }
}

impl core::fmt::Debug for Runner {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Runner").field("input_len", &self.len).finish()
    }
}

/// Why a run of a loaded plan failed.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RunError {
    /// A runner asked for more rows than the plan was made for.
    #[error("a plan of {plan_rows} rows cannot run {batch}")]
    PlanTooSmall {
        /// Rows the plan was made for.
        plan_rows: usize,
        /// Rows asked for.
        batch: usize,
    },
    /// Input of the wrong length.
    #[error("{got} inputs for [{batch}, {width}]")]
    InputLength {
        /// Values given.
        got: usize,
        /// Rows.
        batch: usize,
        /// Values a row.
        width: usize,
    },
    /// A tensor not as the plan promised.
    #[error("{0}")]
    Tensor(&'static str),
    /// tract's own error.
    #[error("tract: {0}")]
    Tract(String),
}

fn tract(e: tract_onnx::prelude::TractError) -> RunError {
    RunError::Tract(format!("{e:#}"))
}

impl Runner {
    /// A runner of `plan` for `[batch, width]` input.
    pub fn new(plan: &Plan, batch: usize, width: usize) -> Result<Self, RunError> {
        Self::padded(plan, batch, batch, width)
    }

    /// A runner of `batch` rows on a plan made for `plan_rows` (at least `batch`): the rows past
    /// `batch` stay zero and their outputs are not read. See [`padded_rows`].
    pub fn padded(plan: &Plan, batch: usize, plan_rows: usize, width: usize) -> Result<Self, RunError> {
        use tract_onnx::prelude::*;
        if plan_rows < batch {
            return Err(RunError::PlanTooSmall { plan_rows, batch });
        }
        let state = plan.spawn().map_err(tract)?;
        let input = std::sync::Arc::new(Tensor::zero::<f32>(&[plan_rows, width]).map_err(tract)?);
        Ok(Self { state: std::sync::Mutex::new((state, input)), len: batch * width, rows: batch, plan_rows })
    }

    /// Fills the input (row-major, `batch * width` values) with `fill`, runs the plan and hands
    /// the first output (row-major) to `read`.
    pub fn run<R>(&mut self, fill: impl FnOnce(&mut [f32]), read: impl FnOnce(&[f32]) -> R) -> Result<R, RunError> {
        use tract_onnx::prelude::*;
        let (state, input) = self.state.get_mut().unwrap_or_else(std::sync::PoisonError::into_inner);
        // tract has let go of the last run's input, so this is the same buffer, not a copy
        let mut view = std::sync::Arc::make_mut(input).to_plain_array_view_mut::<f32>().map_err(tract)?;
        let x = view.as_slice_mut().ok_or(RunError::Tensor("the input tensor is not contiguous"))?;
        fill(x.get_mut(..self.len).ok_or(RunError::Tensor("the input tensor is short"))?);
        let out = state.run(tvec!(input.clone().into_tvalue())).map_err(tract)?;
        let y = out.first().ok_or(RunError::Tensor("the model gave no output"))?;
        let y = y.to_plain_array_view::<f32>().map_err(tract)?;
        let y = y.as_slice().ok_or(RunError::Tensor("the output tensor is not contiguous"))?;
        // the batch's rows only, not the padding's
        let keep = y.len() / self.plan_rows.max(1) * self.rows;
        Ok(read(&y[..keep.min(y.len())]))
    }
}

/// Runs a loaded plan once on `[batch, width]` row-major input; returns the first output,
/// row-major (a [`Runner`] for repeated calls).
pub fn run(plan: &Plan, input: Vec<f32>, batch: usize, width: usize) -> Result<Vec<f32>, RunError> {
    if input.len() != batch * width {
        return Err(RunError::InputLength { got: input.len(), batch, width });
    }
    Runner::new(plan, batch, width)?.run(|x| x.copy_from_slice(&input), <[f32]>::to_vec)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::onnx_predictor::OnnxPredictor;
    use crate::predict::Predictor;
    use crate::JOINTS;

    fn layers() -> Vec<DenseLayer> {
        // 4 inputs -> 3 hidden (ReLU) -> 2 outputs, small exact numbers
        vec![
            (vec![vec![1.0, 0.0, 0.0, -1.0], vec![0.5, 0.5, 0.0, 0.0], vec![-1.0, 0.0, 0.0, 0.0]], vec![0.0, 0.1, 0.0]),
            (vec![vec![1.0, 1.0, 1.0], vec![0.0, 2.0, 0.0]], vec![0.0, -0.5]),
        ]
    }

    fn forward(l: &[DenseLayer], x: &[f32]) -> Vec<f32> {
        let mut x = x.to_vec();
        for (i, (w, b)) in l.iter().enumerate() {
            x = w.iter().zip(b).map(|(r, b)| r.iter().zip(&x).map(|(a, v)| a * v).sum::<f32>() + b).collect();
            if i + 1 < l.len() {
                x.iter_mut().for_each(|v| *v = v.max(0.0));
            }
        }
        x
    }

    /// A file of this name in a folder of its own, removed with the folder when the test ends.
    fn temp(name: &str) -> (tempfile::TempDir, std::path::PathBuf) {
        let dir = tempfile::Builder::new().prefix("codesign-onnx-").tempdir().expect("temp dir");
        let path = dir.path().join(name);
        (dir, path)
    }

    #[test]
    fn a_written_network_runs_in_tract_with_the_same_outputs() {
        let (_dir, path) = temp("dense.onnx");
        write_dense(&path, &layers(), "x", "y", &[("twinsync.scale", "10".into())]).expect("write");
        let iface = interface(&path).expect("interface");
        assert_eq!((iface.input_width, iface.output_width), (4, 2));
        let plan = load(&path, 2, 4).expect("tract loads it");
        let input = vec![1.0, 2.0, 3.0, 4.0, -1.0, 0.5, 0.0, 2.0];
        let y = run(&plan, input.clone(), 2, 4).expect("runs");
        let expect: Vec<f32> = input.chunks(4).flat_map(|r| forward(&layers(), r)).collect();
        for (a, b) in y.iter().zip(&expect) {
            assert!((a - b).abs() < 1e-6, "{y:?} vs {expect:?}");
        }
    }

    #[test]
    fn a_runner_kept_across_calls_and_its_clones_give_each_input_its_own_outputs() {
        let (_dir, path) = temp("runner.onnx");
        write_dense(&path, &layers(), "x", "y", &[]).expect("write");
        let plan = load(&path, 2, 4).expect("tract loads it");
        let inputs: Vec<Vec<f32>> =
            (0..5).map(|k| (0..8).map(|i| (i as f32 - 3.0) * (k as f32 + 1.0) * 0.25).collect()).collect();
        let expect = |x: &[f32]| -> Vec<f32> { x.chunks(4).flat_map(|r| forward(&layers(), r)).collect() };
        let close = |a: &[f32], b: &[f32]| a.len() == b.len() && a.iter().zip(b).all(|(a, b)| (a - b).abs() < 1e-6);
        let mut r = Runner::new(&plan, 2, 4).expect("runner");
        for x in &inputs[..3] {
            let y = r.run(|b| b.copy_from_slice(x), <[f32]>::to_vec).expect("runs");
            assert!(close(&y, &expect(x)), "{y:?}");
        }
        // a clone has its own input: running it does not change what the original computes
        let mut c = r.clone();
        let yc = c.run(|b| b.copy_from_slice(&inputs[3]), <[f32]>::to_vec).expect("clone runs");
        let y = r.run(|b| b.copy_from_slice(&inputs[4]), <[f32]>::to_vec).expect("runs");
        assert!(close(&yc, &expect(&inputs[3])) && close(&y, &expect(&inputs[4])), "{yc:?} {y:?}");
        // the input is filled whole each time: a fill that writes nothing leaves the last input
        let again = r.run(|_| {}, <[f32]>::to_vec).expect("runs");
        assert!(close(&again, &expect(&inputs[4])));
        assert!(run(&plan, vec![0.0; 7], 2, 4).is_err(), "a wrong-sized input is an error, not a panic");
    }

    #[test]
    fn a_padded_runner_gives_its_rows_what_an_exact_one_does_and_no_more() {
        let (_dir, path) = temp("padded.onnx");
        write_dense(&path, &layers(), "x", "y", &[]).expect("write");
        let rows = 3;
        let padded = padded_rows(rows);
        assert_eq!((padded_rows(1), padded_rows(7), padded_rows(8), padded_rows(9)), (8, 8, 8, 16));
        let exact = load(&path, rows, 4).expect("tract loads it");
        let wide = load(&path, padded, 4).expect("tract loads it");
        let mut a = Runner::new(&exact, rows, 4).expect("runner");
        let mut b = Runner::padded(&wide, rows, padded, 4).expect("runner");
        for k in 0..4 {
            let x: Vec<f32> = (0..rows * 4).map(|i| (i as f32 - 5.0) * (k as f32 + 1.0) * 0.2).collect();
            let ya = a.run(|v| v.copy_from_slice(&x), <[f32]>::to_vec).expect("runs");
            let yb = b.run(|v| v.copy_from_slice(&x), <[f32]>::to_vec).expect("runs");
            assert_eq!(ya.len(), yb.len(), "the padding's outputs are not handed out");
            assert!(ya.iter().zip(&yb).all(|(p, q)| (p - q).abs() < 1e-6), "{ya:?} vs {yb:?}");
        }
        assert!(Runner::padded(&wide, padded + 1, padded, 4).is_err(), "more rows than the plan is an error");
    }

    /// The shape of graph `torch.onnx.export` writes for `nn.Linear` when it does not fuse to Gemm:
    /// MatMul with `[in, out]` weights, then Add; no twinsync metadata.
    fn pytorch_style(path: &std::path::Path, l_in: usize, h: usize) {
        let w: Vec<f32> = (0..l_in * h).map(|k| if k % (h + 1) == 0 { 1.0 } else { 0.0 }).collect();
        let graph = pb::GraphProto {
            node: vec![
                pb::NodeProto {
                    input: vec!["input.1".into(), "weight_t".into()],
                    output: vec!["mm".into()],
                    op_type: "MatMul".into(),
                    name: "/fc/MatMul".into(),
                    ..Default::default()
                },
                pb::NodeProto {
                    input: vec!["mm".into(), "bias".into()],
                    output: vec!["out".into()],
                    op_type: "Add".into(),
                    name: "/fc/Add".into(),
                    ..Default::default()
                },
            ],
            name: "main_graph".into(),
            initializer: vec![tensor("weight_t", &[l_in, h], w), tensor("bias", &[h], vec![0.0; h])],
            input: vec![value_info("input.1", l_in)],
            output: vec![value_info("out", h)],
            ..Default::default()
        };
        let model = pb::ModelProto {
            ir_version: 7,
            opset_import: vec![pb::OperatorSetIdProto { domain: String::new(), version: 17 }],
            producer_name: "pytorch".into(),
            graph: Some(graph),
            ..Default::default()
        };
        std::fs::write(path, model.encode_to_vec()).expect("write");
    }

    #[test]
    fn a_pytorch_style_export_drops_in_as_a_predictor() {
        // a "predictor" that copies input slot k to output slot k: with L_in = H = 8 it repeats
        // the last eight slots (relative to the newest), which is easy to check
        let (_dir, path) = temp("torch.onnx");
        pytorch_style(&path, 8, 8);
        let mut p = OnnxPredictor::load(&path).expect("loads without twinsync metadata");
        assert_eq!((p.input_len(), p.horizon()), (8, 8));
        let history: Vec<[f64; JOINTS]> = (0..8).map(|i| [i as f64 * 0.01; JOINTS]).collect();
        let mut out = Vec::new();
        p.predict(&history, 8, &mut out);
        assert_eq!(p.failures(), 0);
        // output s = input s = history[s] - last; plus last back: history[s]
        for (s, q) in out.iter().enumerate() {
            assert!((q[3] - history[s][3]).abs() < 1e-6, "slot {s}: {}", q[3]);
        }
    }

    #[test]
    fn a_residual_model_corrects_the_kalman_filter_it_names() {
        use crate::predict::{KalmanCa, Predictor};
        // L_in = 8, H = 4: output slot s = 0.5 * input slot 7 - 0.5 * input slot 0 (scaled)
        let mut w = vec![vec![0.0f32; 8]; 4];
        for row in &mut w {
            row[7] = 0.5;
            row[0] = -0.5;
        }
        let layers = vec![(w, vec![0.0f32; 4])];
        let (_dir, path) = temp("residual.onnx");
        let meta = [("twinsync.residual_over", "kalman-ca".to_string())];
        write_dense(&path, &layers, "history", "prediction", &meta).expect("written");
        let mut p = OnnxPredictor::load(&path).expect("loads");
        assert!(p.is_residual());
        let history: Vec<[f64; JOINTS]> = (0..8).map(|i| [(i as f64 * 0.02).powi(2) + 0.1; JOINTS]).collect();
        let (mut out, mut base) = (Vec::new(), Vec::new());
        p.predict(&history, 4, &mut out);
        KalmanCa::every_slot().predict(&history, 4, &mut base);
        // the correction, unscaled: 0.5 (h7 - h0)
        let correction = 0.5 * (history[7][0] - history[0][0]);
        for s in 0..4 {
            assert!((out[s][2] - (base[s][2] + correction)).abs() < 1e-6, "slot {s}: {} vs {}", out[s][2], base[s][2]);
        }
        // an unknown base is refused with its value, not run as a plain model
        let meta = [("twinsync.residual_over", "oracle".to_string())];
        write_dense(&path, &layers, "history", "prediction", &meta).expect("written");
        match OnnxPredictor::load(&path) {
            Err(OnnxError::Convention { message, .. }) => assert!(message.contains("oracle"), "{message}"),
            other => panic!("expected a convention error, got {other:?}"),
        }
    }

    /// Fuzz find 10 (onnx_model, CI's smoke on 2026-12-20): a graph output that no node, input
    /// or initialiser makes panicked inside tract-onnx's loader (an index into its name map).
    #[test]
    fn an_output_no_node_makes_is_refused_not_a_panic() {
        let (_dir, path) = temp("dangling-output.onnx");
        let (nodes, inits) = dense_nodes(&layers(), "x", "y");
        let (in_w, out_w) = widths(&layers());
        std::fs::write(&path, model_bytes(nodes, inits, ("x", in_w), ("nowhere", out_w), &[])).expect("write");
        match interface(&path) {
            Err(OnnxError::Convention { message, .. }) => {
                assert!(message.contains("`nowhere` is made by no node"), "{message}")
            }
            other => panic!("{other:?}"),
        }
        // the actors' loaders refuse it too (agent's policy tests)
        assert!(crate::onnx_predictor::OnnxPredictor::load(&path).is_err());
    }

    #[test]
    fn files_that_break_the_convention_are_refused_clearly() {
        let (_dir, path) = temp("junk.onnx");
        std::fs::write(&path, b"\x08\x01garbage that is not protobuf \xff\xff").expect("write");
        assert!(matches!(interface(&path), Err(OnnxError::Convention { .. })));
        assert!(matches!(OnnxPredictor::load(std::path::Path::new("/nonexistent.onnx")), Err(OnnxError::Io { .. })));
    }
}
