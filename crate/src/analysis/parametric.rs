//! Any system description with one parameter set by key: what sweeps, influence tables and
//! parametric loci vary.
//!
//! Keys: a drive model's parameter keys (`"A"`, `"V"`, `"m"`, …, see the model's metadata);
//! for a block diagram `"b<k>.<param>"` with `k` the block's depth-first index (0-based) and
//! `param` its key (e.g. `"b0.K"`); for a transfer function `"num[i]"`, `"den[i]"` or `"delay"`.
//! State-space descriptions have no named parameters.

use crate::blocks::Node;
use crate::description::{Description, System, TfSpec};
use crate::error::{Error, Result};

/// A copy of `description` with parameter `key` set to `value` (validated when the system is
/// evaluated, so range errors name the parameter).
pub fn with_param(description: &Description, key: &str, value: f64) -> Result<Description> {
    let mut out = description.clone();
    match &mut out.system {
        System::Model(model) => {
            model.params_mut().insert(key.to_string(), value);
        }
        System::Blocks(tree) => set_block_param(tree, key, value)?,
        System::Tf(tf) => *tf_slot(tf, key)? = value,
        System::Ss(_) => {
            return Err(Error::Invalid {
                what: format!("a state-space description has no parameter '{key}'"),
            })
        }
    }
    Ok(out)
}

/// The coefficient `num[i]`, `den[i]` or the `delay` of a typed transfer function (the key
/// logic of [`with_param`] for coefficients, shared with the loop's design keys).
pub(crate) fn tf_slot<'a>(tf: &'a mut TfSpec, key: &str) -> Result<&'a mut f64> {
    let allowed = format!(
        "num[0..{}], den[0..{}] or delay",
        tf.num.len(),
        tf.den.len()
    );
    let slot = if key == "delay" {
        Some(&mut tf.delay)
    } else if let Some(i) = index_of(key, "num") {
        tf.num.get_mut(i)
    } else if let Some(i) = index_of(key, "den") {
        tf.den.get_mut(i)
    } else {
        None
    };
    slot.ok_or_else(|| unknown(key, &allowed))
}

fn unknown(key: &str, allowed: &str) -> Error {
    Error::Invalid {
        what: format!("unknown parameter '{key}' (allowed: {allowed})"),
    }
}

/// `i` from `"<name>[i]"`.
fn index_of(key: &str, name: &str) -> Option<usize> {
    key.strip_prefix(name)?
        .strip_prefix('[')?
        .strip_suffix(']')?
        .parse()
        .ok()
}

/// Set `b<k>.<param>` of a block tree (the key logic of [`with_param`] for blocks, shared with
/// the loop's design keys); an error names the key and what is allowed.
pub(crate) fn set_block_param(tree: &mut Node, key: &str, value: f64) -> Result<()> {
    let Some((index, param)) = parse_block_key(key) else {
        return Err(unknown(key, "b<k>.<param>, e.g. b0.K"));
    };
    let mut count = 0;
    let block = nth_block(tree, index, &mut count)
        .ok_or_else(|| unknown(key, &format!("block indices 0..{count}")))?;
    if !block.kind.params().iter().any(|s| s.key == param) {
        let keys: Vec<&str> = block.kind.params().iter().map(|s| s.key).collect();
        return Err(unknown(key, &keys.join(", ")));
    }
    block.params.insert(param.to_string(), value);
    Ok(())
}

/// `(k, param)` from `"b<k>.<param>"`.
fn parse_block_key(key: &str) -> Option<(usize, &str)> {
    let (k, param) = key.strip_prefix('b')?.split_once('.')?;
    Some((k.parse().ok()?, param))
}

/// The value of `b<k>.<param>` in a block tree (the block's default when not given); `None` for
/// a key the tree does not have.
pub(crate) fn block_param(tree: &Node, key: &str) -> Option<f64> {
    let (index, param) = parse_block_key(key)?;
    tree.blocks().get(index)?.param_set().ok()?.get(param).ok()
}

/// The `index`-th block in depth-first order; `count` ends as the number of blocks visited.
fn nth_block<'a>(
    node: &'a mut Node,
    index: usize,
    count: &mut usize,
) -> Option<&'a mut crate::blocks::tree::Block> {
    match node {
        Node::Block(b) => {
            *count += 1;
            (*count - 1 == index).then_some(b)
        }
        Node::Series(children) | Node::Parallel(children) => {
            children.iter_mut().find_map(|c| nth_block(c, index, count))
        }
        Node::Feedback {
            forward, feedback, ..
        } => nth_block(forward, index, count).or_else(|| nth_block(feedback, index, count)),
    }
}
