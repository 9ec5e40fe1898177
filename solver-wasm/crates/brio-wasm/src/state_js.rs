//! The solved `State` as a JS object, built on the JS side.
//!
//! Converting the nested State field by field through the boundary (serde-wasm-bindgen) costs
//! about 0.1 ms per frame on a 82-link humanoid, ten times the solve's own bookkeeping. Instead,
//! every number goes out in one `Float64Array` view of wasm memory, the names that never change
//! (links, joints, objectives) go out once and are cached on the JS side, and the few proximity
//! names go out per frame; a small JS function assembles exactly the object serde would have
//! built (same fields, same order, same values), which V8 does in a few microseconds.
//!
//! Given a State it returned before (`Solver.solveInto`), the same function overwrites it in place
//! instead: the object tree is ~95 % of a frame's JS garbage (a fresh process solving Romeo, 82
//! links, 1800 frames: 33 young-generation collections with a new tree per frame, 1–2 without
//! one), and each collection lands inside a frame (~0.3–0.5 ms, far more when another process
//! holds the core the scavenger's helper threads wait for).

use brio_core::{State, Transform};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(inline_js = r#"
export function assembleState(names, nums, proximityNames, into) {
  // `into`: a State of the same solver to overwrite in place (no new objects), or null.
  const o = into && into.jointValues?.length === names.variables && into.joints?.length === names.joints.length
    && into.frames?.length === names.links.length && into.costs?.length === names.costs.length ? into : null;
  let i = 0;
  // New vectors as literals (packed doubles from the start: the least garbage).
  const fresh = (n) => (n === 3 ? [nums[i++], nums[i++], nums[i++]] : n === 4 ? [nums[i++], nums[i++], nums[i++], nums[i++]] : Array.from(nums.subarray(i, (i += n))));
  const vec = (a, n) => {
    if (!a) return fresh(n);
    for (let k = 0; k < n; k++) a[k] = nums[i++];
    return a;
  };
  const transform = (t) => (t ? (vec(t.translation, 3), vec(t.rotation, 4), t) : { translation: vec(null, 3), rotation: vec(null, 4) });
  const time = nums[i++];
  const jointValues = vec(o?.jointValues, names.variables);
  const joints = o ? (o.joints.forEach((j) => (j.value = nums[i++])), o.joints) : names.joints.map((name) => ({ name, value: nums[i++] }));
  const origin = transform(o?.origin);
  const frames = o
    ? (o.frames.forEach((f) => (transform(f.world), transform(f.local))), o.frames)
    : names.links.map((link) => ({ link, world: transform(), local: transform() }));
  const proximity = o ? o.proximity : [];
  const count = proximityNames.length >> 1;
  if (proximity.length > count) proximity.length = count;
  for (let k = 0; k < count; k++) {
    const p = proximity[k];
    const shape1 = proximityNames[2 * k], shape2 = proximityNames[2 * k + 1];
    if (p) {
      p.shape1 = shape1;
      p.shape2 = shape2;
      p.distance = nums[i++];
      vec(p.points[0], 3);
      vec(p.points[1], 3);
    } else proximity.push({ shape1, shape2, distance: nums[i++], points: [vec(null, 3), vec(null, 3)] });
  }
  const centerOfMass = vec(o?.centerOfMass, 3);
  const costs = o ? (o.costs.forEach((c) => ((c.cost = nums[i++]), (c.weight = nums[i++]))), o.costs) : names.costs.map((name) => ({ name, cost: nums[i++], weight: nums[i++] }));
  const totalCost = nums[i++];
  const iterations = nums[i++];
  const converged = nums[i++] !== 0;
  if (!o) return { time, jointValues, joints, origin, frames, proximity, centerOfMass, costs, totalCost, iterations, converged };
  o.time = time;
  o.totalCost = totalCost;
  o.iterations = iterations;
  o.converged = converged;
  return o;
}

export function stateNames(variables, joints, links, costs) {
  return { variables, joints, links, costs };
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = assembleState)]
    fn assemble_state(names: &JsValue, nums: &[f64], proximity_names: &js_sys::Array, into: &JsValue) -> JsValue;
    #[wasm_bindgen(js_name = stateNames)]
    fn state_names(variables: usize, joints: js_sys::Array, links: js_sys::Array, costs: js_sys::Array) -> JsValue;
}

/// Reused buffers and the names cached on the JS side.
#[derive(Default)]
pub(crate) struct StateWriter {
    nums: Vec<f64>,
    names: Option<JsValue>,
    /// The counts the cached names were made for (they never change for one solver).
    counts: (usize, usize, usize, usize),
}

impl StateWriter {
    /// The State as a new JS object, or written into `into` (a State this writer returned before,
    /// same solver) in place, allocating nothing but the proximity entries beyond the last frame's.
    pub fn write(&mut self, s: &State, into: &JsValue) -> JsValue {
        let counts = (s.joint_values.len(), s.joints.len(), s.frames.len(), s.costs.len());
        if self.counts != counts {
            self.names = None;
            self.counts = counts;
        }
        let names = self.names.get_or_insert_with(|| {
            let list = |names: &mut dyn Iterator<Item = &String>| names.map(|n| JsValue::from_str(n)).collect::<js_sys::Array>();
            state_names(
                counts.0,
                list(&mut s.joints.iter().map(|j| &j.name)),
                list(&mut s.frames.iter().map(|f| &f.link)),
                list(&mut s.costs.iter().map(|c| &c.name)),
            )
        });
        let n = &mut self.nums;
        n.clear();
        n.push(s.time);
        n.extend_from_slice(&s.joint_values);
        n.extend(s.joints.iter().map(|j| j.value));
        push_transform(n, &s.origin);
        for f in &s.frames {
            push_transform(n, &f.world);
            push_transform(n, &f.local);
        }
        let proximity_names = js_sys::Array::new_with_length(2 * s.proximity.len() as u32);
        for (k, p) in s.proximity.iter().enumerate() {
            proximity_names.set(2 * k as u32, JsValue::from_str(&p.shape1));
            proximity_names.set(2 * k as u32 + 1, JsValue::from_str(&p.shape2));
            n.push(p.distance);
            n.extend_from_slice(&p.points[0]);
            n.extend_from_slice(&p.points[1]);
        }
        n.extend_from_slice(&s.center_of_mass);
        for c in &s.costs {
            n.push(c.cost);
            n.push(c.weight);
        }
        n.push(s.total_cost);
        n.push(s.iterations as f64);
        n.push(if s.converged { 1.0 } else { 0.0 });
        assemble_state(names, n, &proximity_names, into)
    }
}

fn push_transform(n: &mut Vec<f64>, t: &Transform) {
    n.extend_from_slice(&t.translation);
    n.extend_from_slice(&t.rotation);
}
