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

pub(crate) fn non_negative(value: f64, field: &str) -> Result<f64> {
    if !value.is_finite() || value < 0.0 {
        return Err(ValidationError::new(
            field,
            format!("must be a finite number >= 0, got {value}"),
        ));
    }
    Ok(value)
}

pub(crate) fn positive(value: f64, field: &str) -> Result<f64> {
    if !value.is_finite() || value <= 0.0 {
        return Err(ValidationError::new(
            field,
            format!("must be a finite number > 0, got {value}"),
        ));
    }
    Ok(value)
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
