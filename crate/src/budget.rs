//! The work budget of a request as a whole. Each field of a request has its own range, but a
//! product of allowed values (2000 sweep values × 10⁶ figure samples × order 7) can still ask for
//! hours of work; in a browser that freezes the worker and the user's work with it. Each
//! command that multiplies work states its product here and refuses a request beyond its
//! budget, naming the product and its factors, before doing any of the work.
//!
//! The budgets are set so that the largest accepted request takes about ten seconds natively
//! (a little more in WebAssembly), and the defaults of every command stay far inside them.

use crate::error::{short, Error, Result};

/// `sweep`: values × (definitions.samples + time_samples + frequency_samples) × order.
/// The default sweep of the pneumatic motor over 2000 values is 6.8·10⁷ (about 7 s).
pub const SWEEP_BUDGET: f64 = 1e8;

/// `influence`: (Σ values of every sweep) × definitions.samples × order.
pub const INFLUENCE_BUDGET: f64 = 1e8;

/// `optimize`: (options.starts + 1) × evaluations per start × time samples. The default
/// two-parameter search on 2001 samples is 8·10⁵; 83 starts on 3001 samples reach the budget
/// (about 3 s; 1001 starts were 1.2·10⁹ and 35 s).
pub const OPTIMIZE_BUDGET: f64 = 1e8;

/// Refuse the work `∏ factors` of `command` beyond `budget`. The message names the product,
/// each factor's value and the budget, e.g. "sweep: values × samples × order = 2000 × 1011400 ×
/// 3 = 6.1e9 exceeds the work budget of 1e8: lower one of the factors".
pub fn check(command: &str, factors: &[(&str, f64)], budget: f64) -> Result<()> {
    let work: f64 = factors.iter().map(|(_, v)| v).product();
    if work <= budget {
        return Ok(());
    }
    let names: Vec<&str> = factors.iter().map(|(n, _)| *n).collect();
    let values: Vec<String> = factors.iter().map(|(_, v)| short(*v)).collect();
    Err(Error::Invalid {
        what: format!(
            "{command}: {} = {} = {} exceeds the work budget of {}: lower one of the factors",
            names.join(" × "),
            values.join(" × "),
            short_rounded(work),
            short(budget)
        ),
    })
}

/// Three significant digits: a work estimate needs no more.
fn short_rounded(x: f64) -> String {
    short(format!("{x:.2e}").parse().unwrap_or(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_names_the_product_and_its_factors() {
        assert!(check("sweep", &[("values", 10.0), ("order", 3.0)], 30.0).is_ok());
        let e = check("sweep", &[("values", 2000.0), ("samples", 1011400.0)], 1e8)
            .unwrap_err()
            .to_string();
        assert_eq!(
            e,
            "sweep: values × samples = 2000 × 1011400 = 2.02e9 exceeds the work budget of 1e8: \
             lower one of the factors"
        );
    }
}
