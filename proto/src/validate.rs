use star_domain::ValidationError;
use std::collections::HashSet;

pub(crate) type Result<T> = std::result::Result<T, ValidationError>;

pub(crate) fn required<T>(value: Option<T>, field: &str) -> Result<T> {
    value.ok_or_else(|| ValidationError::new(field, "is required"))
}

pub(crate) fn non_empty(value: String, field: &str) -> Result<String> {
    if value.trim().is_empty() {
        return Err(ValidationError::new(field, "must not be empty"));
    }
    Ok(value)
}

/// The largest magnitude of any quantity on the wire (seconds: 31 years; metres: a million
/// km; grams: a thousand tonnes): anything beyond is a unit error, and bounding it keeps
/// every sum of such values finite.
pub const MAX_MAGNITUDE: f64 = 1e9;

/// The longest service limit (wait, detour, idle threshold): a day.
pub const MAX_LIMIT_S: f64 = 86_400.0;

pub(crate) fn non_negative(value: f64, field: &str) -> Result<f64> {
    if !value.is_finite() || !(0.0..=MAX_MAGNITUDE).contains(&value) {
        return Err(ValidationError::new(
            field,
            format!("must be a finite number in [0, {MAX_MAGNITUDE:e}], got {value}"),
        ));
    }
    Ok(value)
}

/// Any finite number within the wire's magnitude (a reward, a coordinate).
pub(crate) fn finite(value: f64, field: &str) -> Result<f64> {
    if !value.is_finite() || value.abs() > MAX_MAGNITUDE {
        return Err(ValidationError::new(
            field,
            format!("must be a finite number within ±{MAX_MAGNITUDE:e}, got {value}"),
        ));
    }
    Ok(value)
}

pub(crate) fn positive(value: f64, field: &str) -> Result<f64> {
    if !value.is_finite() || value <= 0.0 || value > MAX_MAGNITUDE {
        return Err(ValidationError::new(
            field,
            format!("must be a finite number in (0, {MAX_MAGNITUDE:e}], got {value}"),
        ));
    }
    Ok(value)
}

/// A service limit in seconds: >= 0 (or > 0 when `positive`) and at most [`MAX_LIMIT_S`].
pub(crate) fn limit_s(value: f64, field: &str, positive: bool) -> Result<f64> {
    let low_ok = if positive { value > 0.0 } else { value >= 0.0 };
    if !value.is_finite() || !low_ok || value > MAX_LIMIT_S {
        let low = if positive { "(0" } else { "[0" };
        return Err(ValidationError::new(
            field,
            format!("must be a number of seconds in {low}, {MAX_LIMIT_S}], got {value}"),
        ));
    }
    Ok(value)
}

/// A seat count: 1 ..= `max` (0 is refused with `zero_hint`).
pub(crate) fn seats(value: u32, max: u32, field: &str, zero_hint: &str) -> Result<u32> {
    match value {
        0 => Err(ValidationError::new(
            field,
            format!("must be at least 1{zero_hint}"),
        )),
        n if n > max => Err(ValidationError::new(
            field,
            format!("must be at most {max}, got {n}"),
        )),
        n => Ok(n),
    }
}

/// Converts each item, prefixing errors with `field[i]` and the item's id.
pub(crate) fn each<P, D>(
    items: Vec<P>,
    field: &str,
    id_of: impl Fn(&P) -> String,
    convert: impl Fn(P) -> Result<D>,
) -> Result<Vec<D>> {
    items
        .into_iter()
        .enumerate()
        .map(|(i, item)| {
            let id = id_of(&item);
            convert(item).map_err(|e| {
                let e = e.within(&format!("{field}[{i}]"));
                if e.subject.is_none() && !id.is_empty() {
                    e.with_subject(id)
                } else {
                    e
                }
            })
        })
        .collect()
}

/// Fails on the first id seen twice.
pub(crate) fn unique<'a>(ids: impl IntoIterator<Item = (&'a str, String)>) -> Result<()> {
    let mut seen = HashSet::new();
    for (id, field) in ids {
        if !seen.insert(id) {
            return Err(ValidationError::new(field, "duplicate id").with_subject(id));
        }
    }
    Ok(())
}

pub(crate) fn enum_value<E: TryFrom<i32>>(value: i32, field: &str) -> Result<E> {
    E::try_from(value)
        .map_err(|_| ValidationError::new(field, format!("unknown enum value {value}")))
}

/// Turns a domain validation error into the gRPC status every service returns for it.
pub trait IntoStatus {
    fn into_status(self) -> tonic::Status;
}

impl IntoStatus for ValidationError {
    fn into_status(self) -> tonic::Status {
        tonic::Status::invalid_argument(self.to_string())
    }
}
