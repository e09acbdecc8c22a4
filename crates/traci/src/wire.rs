//! The wire format: value type tags, the payload encoder and the reply decoder.
use super::*;

pub(super) const TYPE_UBYTE: u8 = 0x07;
pub(super) const TYPE_BYTE: u8 = 0x08;
pub(super) const TYPE_INTEGER: u8 = 0x09;
pub(super) const TYPE_DOUBLE: u8 = 0x0B;
pub(super) const TYPE_STRING: u8 = 0x0C;
pub(super) const TYPE_STRINGLIST: u8 = 0x0E;
pub(super) const TYPE_COMPOUND: u8 = 0x0F;
pub(super) const TYPE_DOUBLELIST: u8 = 0x10;
pub(super) const TYPE_COLOR: u8 = 0x11;
pub(super) const POSITION_2D: u8 = 0x01;
pub(super) const POSITION_3D: u8 = 0x03;

/// Encoder of one command's payload.
#[derive(Debug, Default)]
pub(super) struct Payload(pub(super) Vec<u8>);

impl Payload {
    pub(super) fn ubyte(mut self, v: u8) -> Self {
        self.0.push(v);
        self
    }
    pub(super) fn double(mut self, v: f64) -> Self {
        self.0.extend_from_slice(&v.to_be_bytes());
        self
    }
    pub(super) fn string(mut self, s: &str) -> Self {
        self.0.extend_from_slice(&(s.len() as i32).to_be_bytes());
        self.0.extend_from_slice(s.as_bytes());
        self
    }
    pub(super) fn typed_int(mut self, v: i32) -> Self {
        self.0.push(TYPE_INTEGER);
        self.0.extend_from_slice(&v.to_be_bytes());
        self
    }
    pub(super) fn typed_double(mut self, v: f64) -> Self {
        self.0.push(TYPE_DOUBLE);
        self.0.extend_from_slice(&v.to_be_bytes());
        self
    }
    pub(super) fn typed_byte(mut self, v: u8) -> Self {
        self.0.push(TYPE_BYTE);
        self.0.push(v);
        self
    }
    pub(super) fn compound(mut self, items: i32) -> Self {
        self.0.push(TYPE_COMPOUND);
        self.0.extend_from_slice(&items.to_be_bytes());
        self
    }
    pub(super) fn typed_string(self, s: &str) -> Self {
        self.ubyte(TYPE_STRING).string(s)
    }
    pub(super) fn typed_string_list(mut self, items: &[&str]) -> Self {
        self.0.push(TYPE_STRINGLIST);
        self.0
            .extend_from_slice(&(items.len() as i32).to_be_bytes());
        items.iter().fold(self, |p, s| p.string(s))
    }
}

/// Decoder over one reply.
pub(super) struct Cursor<'a> {
    pub(super) data: &'a [u8],
    pub(super) pos: usize,
}

impl<'a> Cursor<'a> {
    pub(super) fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|e| *e <= self.data.len())
            .ok_or_else(|| {
                TraciError::Protocol(format!(
                    "reply truncated: need {n} bytes at {}, have {}",
                    self.pos,
                    self.data.len()
                ))
            })?;
        let s = &self.data[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    pub(super) fn ubyte(&mut self) -> Result<u8> {
        Ok(self.take(1)?[0])
    }
    pub(super) fn int(&mut self) -> Result<i32> {
        Ok(i32::from_be_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    pub(super) fn double(&mut self) -> Result<f64> {
        Ok(f64::from_be_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    pub(super) fn count(&mut self) -> Result<usize> {
        let n = self.int()?;
        usize::try_from(n).map_err(|_| TraciError::Protocol(format!("negative length {n}")))
    }
    pub(super) fn string(&mut self) -> Result<String> {
        let n = self.count()?;
        Ok(String::from_utf8_lossy(self.take(n)?).into_owned())
    }
    pub(super) fn value(&mut self) -> Result<Value> {
        let ty = self.ubyte()?;
        Ok(match ty {
            TYPE_UBYTE => Value::UByte(self.ubyte()?),
            TYPE_BYTE => Value::Byte(self.ubyte()? as i8),
            TYPE_INTEGER => Value::Int(self.int()?),
            TYPE_DOUBLE => Value::Double(self.double()?),
            TYPE_STRING => Value::String(self.string()?),
            TYPE_STRINGLIST => {
                let n = self.count()?;
                Value::StringList((0..n).map(|_| self.string()).collect::<Result<_>>()?)
            }
            TYPE_DOUBLELIST => {
                let n = self.count()?;
                Value::DoubleList((0..n).map(|_| self.double()).collect::<Result<_>>()?)
            }
            POSITION_2D => Value::Position2D(self.double()?, self.double()?),
            POSITION_3D => Value::Position3D(self.double()?, self.double()?, self.double()?),
            TYPE_COLOR => {
                let c = self.take(4)?;
                Value::Color([c[0], c[1], c[2], c[3]])
            }
            TYPE_COMPOUND => {
                let n = self.count()?;
                Value::Compound((0..n).map(|_| self.value()).collect::<Result<_>>()?)
            }
            other => {
                return Err(TraciError::Protocol(format!(
                    "unsupported value type 0x{other:02x}"
                )));
            }
        })
    }
    /// The length prefix of a command inside a reply; returns the command's end offset.
    pub(super) fn command_start(&mut self) -> Result<usize> {
        let start = self.pos;
        let short = self.ubyte()?;
        let len = if short == 0 {
            self.count()?
        } else {
            usize::from(short)
        };
        Ok(start + len)
    }
}

pub(super) fn read_subscription(c: &mut Cursor<'_>) -> Result<SubscriptionResult> {
    let end = c.command_start()?;
    let response = c.ubyte()?;
    let object = c.string()?;
    let n = c.ubyte()?;
    let mut values = Vec::with_capacity(usize::from(n));
    for _ in 0..n {
        let variable = c.ubyte()?;
        let status = c.ubyte()?;
        let value = c.value()?;
        if status != ids::RTYPE_OK {
            return Err(TraciError::Sumo {
                command: response,
                message: format!("subscribed variable 0x{variable:02x} of '{object}': {value:?}"),
            });
        }
        values.push((variable, value));
    }
    if c.pos != end {
        return Err(TraciError::Protocol(format!(
            "subscription of '{object}' ended at {} instead of {end}",
            c.pos
        )));
    }
    Ok(SubscriptionResult {
        response,
        object,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_nested_values() {
        let mut data = vec![
            TYPE_COMPOUND,
            0,
            0,
            0,
            3,
            TYPE_INTEGER,
            0,
            0,
            0,
            7,
            TYPE_STRING,
            0,
            0,
            0,
            2,
            b'h',
            b'i',
        ];
        data.push(TYPE_STRINGLIST);
        data.extend_from_slice(&1i32.to_be_bytes());
        data.extend_from_slice(&1i32.to_be_bytes());
        data.push(b'x');
        let mut c = Cursor {
            data: &data,
            pos: 0,
        };
        assert_eq!(
            c.value().unwrap(),
            Value::Compound(vec![
                Value::Int(7),
                Value::String("hi".into()),
                Value::StringList(vec!["x".into()])
            ])
        );
        assert_eq!(c.pos, data.len());
    }

    #[test]
    fn truncated_replies_are_protocol_errors() {
        let data = [TYPE_DOUBLE, 0, 0];
        let err = Cursor {
            data: &data,
            pos: 0,
        }
        .value()
        .unwrap_err();
        assert!(matches!(err, TraciError::Protocol(_)), "{err}");
        let err = Cursor {
            data: &[0x42],
            pos: 0,
        }
        .value()
        .unwrap_err();
        assert!(err.to_string().contains("unsupported value type 0x42"));
    }
}
