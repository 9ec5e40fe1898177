//! The solved `State` as a JS object, built on the JS side.
//!
//! Converting the nested State field by field through the boundary (serde-wasm-bindgen) costs
//! about 0.1 ms per frame on a 82-link humanoid, ten times the solve's own bookkeeping. Instead,
//! every number goes out in one `Float64Array` view of wasm memory, the names that never change
//! (links, joints, objectives) go out once and are cached on the JS side, and the few proximity
//! names go out per frame; a small JS function assembles exactly the object serde would have
//! built (same fields, same order, same values), which V8 does in a few microseconds.

use brio_core::{State, Transform};
use wasm_bindgen::prelude::*;

#[wasm_bindgen(inline_js = r#"
export function assembleState(names, nums, proximityNames) {
  let i = 0;
  const vec = (n) => {
    const a = new Array(n);
    for (let k = 0; k < n; k++) a[k] = nums[i++];
    return a;
  };
  const transform = () => ({ translation: vec(3), rotation: vec(4) });
  const time = nums[i++];
  const jointValues = vec(names.variables);
  const joints = names.joints.map((name) => ({ name, value: nums[i++] }));
  const origin = transform();
  const frames = names.links.map((link) => ({ link, world: transform(), local: transform() }));
  const proximity = [];
  for (let k = 0; k + 1 < proximityNames.length; k += 2) {
    proximity.push({ shape1: proximityNames[k], shape2: proximityNames[k + 1], distance: nums[i++], points: [vec(3), vec(3)] });
  }
  const centerOfMass = vec(3);
  const costs = names.costs.map((name) => ({ name, cost: nums[i++], weight: nums[i++] }));
  const totalCost = nums[i++];
  const iterations = nums[i++];
  const converged = nums[i++] !== 0;
  return { time, jointValues, joints, origin, frames, proximity, centerOfMass, costs, totalCost, iterations, converged };
}

export function stateNames(variables, joints, links, costs) {
  return { variables, joints, links, costs };
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = assembleState)]
    fn assemble_state(names: &JsValue, nums: &[f64], proximity_names: &js_sys::Array) -> JsValue;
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
    pub fn to_js(&mut self, s: &State) -> JsValue {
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
        assemble_state(names, n, &proximity_names)
    }
}

fn push_transform(n: &mut Vec<f64>, t: &Transform) {
    n.extend_from_slice(&t.translation);
    n.extend_from_slice(&t.rotation);
}
