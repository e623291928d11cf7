//! A partial [`ModelConfig`] merged over a preset: `tat-sumo train --config FILE`,
//! where FILE holds only the keys that differ (`[decoder.tat] activation = "gelu"`).
//! The overrides are plain JSON values shaped as a part of the config's JSON form
//! (the CLI reads TOML or JSON into one); every key must name a field of the config,
//! so a typo is an error that names the key, not an option silently ignored.

use super::{ModelConfig, ModelError};
use serde_json::Value;

/// `base` with every key of `overrides` replaced. `overrides` is an object shaped as
/// a part of the config (`{"decoder": {"tat": {"activation": "gelu"}}}`); a table
/// merges key by key into the table of the same name, anything else (a number, a
/// string, an array such as `decoder.gru.join`) replaces the value whole.
///
/// Errors name the dotted key: an unknown key (with the keys its table has), a value
/// where the config has a table or the other way round, a value of the wrong type.
/// The result is not [validated](ModelConfig::validate): the caller validates once
/// every change (its own flags too) is in.
pub fn merge_overrides(base: &ModelConfig, overrides: &Value) -> Result<ModelConfig, ModelError> {
    let base_json = serde_json::to_value(base).expect("a config serialises");
    let mut merged = base_json.clone();
    let mut leaves = Vec::new();
    merge_into(&mut merged, overrides, &mut Vec::new(), &mut leaves)?;
    // serde's messages name no field: set each value alone over the base first, so a
    // value of the wrong type is reported with its key.
    for (path, value) in &leaves {
        let mut one = base_json.clone();
        let mut slot = &mut one;
        for k in path {
            slot = &mut slot[k.as_str()];
        }
        *slot = value.clone();
        serde_json::from_value::<ModelConfig>(one)
            .map_err(|e| ModelError::config(path.join("."), e.to_string()))?;
    }
    serde_json::from_value(merged).map_err(|e| ModelError::config("(overrides)", e.to_string()))
}

fn merge_into(
    target: &mut Value,
    over: &Value,
    path: &mut Vec<String>,
    leaves: &mut Vec<(Vec<String>, Value)>,
) -> Result<(), ModelError> {
    let name = |path: &[String]| {
        if path.is_empty() {
            "the config".to_string()
        } else {
            path.join(".")
        }
    };
    let Some(over) = over.as_object() else {
        return Err(ModelError::config(
            name(path),
            "expected a table of keys, found a value",
        ));
    };
    let Some(target) = target.as_object_mut() else {
        return Err(ModelError::config(
            name(path),
            "is a value, not a table of keys",
        ));
    };
    for (key, value) in over {
        path.push(key.clone());
        let Some(slot) = target.get_mut(key) else {
            let known: Vec<&str> = target.keys().map(String::as_str).collect();
            return Err(ModelError::config(
                path.join("."),
                format!("no such key (expected one of: {})", known.join(", ")),
            ));
        };
        match (slot.is_object(), value.is_object()) {
            (true, true) => merge_into(slot, value, path, leaves)?,
            (true, false) => {
                let keys: Vec<&str> = slot
                    .as_object()
                    .map(|o| o.keys().map(String::as_str).collect())
                    .unwrap_or_default();
                return Err(ModelError::config(
                    path.join("."),
                    format!(
                        "is a table (keys: {}), not a value; set its keys one by one",
                        keys.join(", ")
                    ),
                ));
            }
            (false, true) => {
                return Err(ModelError::config(
                    path.join("."),
                    "is a value, not a table of keys",
                ))
            }
            (false, false) => {
                *slot = value.clone();
                leaves.push((path.clone(), value.clone()));
            }
        }
        path.pop();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Activation, DecoderKind, MemoryPe};
    use serde_json::json;

    #[test]
    fn keys_merge_into_the_preset_and_the_rest_stays() {
        let base = ModelConfig::compact();
        let cfg = merge_overrides(
            &base,
            &json!({"decoder": {"kind": "tat-rt", "tat": {"activation": "gelu", "memory_pe": "sine2d"},
                    "gru": {"join": [64, 32]}}, "backbone": {"gpt": {"n_layer": 1}}}),
        )
        .unwrap();
        let mut want = base.clone();
        want.decoder.kind = DecoderKind::TatRt;
        want.decoder.tat.activation = Activation::Gelu;
        want.decoder.tat.memory_pe = MemoryPe::Sine2d;
        want.decoder.gru.join = vec![64, 32];
        want.backbone.gpt.n_layer = 1;
        assert_eq!(cfg, want);
        // No keys: the preset itself.
        assert_eq!(merge_overrides(&base, &json!({})).unwrap(), base);
    }

    #[test]
    fn errors_name_the_key() {
        let base = ModelConfig::compact();
        let err = |v: Value| merge_overrides(&base, &v).unwrap_err().to_string();
        let e = err(json!({"decoder": {"tat": {"activaton": "gelu"}}}));
        assert!(e.contains("decoder.tat.activaton: no such key"), "{e}");
        assert!(e.contains("activation"), "the known keys are listed: {e}");
        let e = err(json!({"decoder": {"tat": {"activation": "relu"}}}));
        assert!(
            e.contains("decoder.tat.activation: unknown variant `relu`"),
            "{e}"
        );
        let e = err(json!({"decoder": {"tat": {"n_layer": 1.5}}}));
        assert!(e.contains("decoder.tat.n_layer"), "{e}");
        let e = err(json!({"decoder": {"tat": 3}}));
        assert!(e.contains("decoder.tat: is a table"), "{e}");
        let e = err(json!({"decoder": {"waypoints": {"n": 3}}}));
        assert!(e.contains("decoder.waypoints: is a value"), "{e}");
        let e = err(json!(3));
        assert!(e.contains("expected a table"), "{e}");
    }
}
