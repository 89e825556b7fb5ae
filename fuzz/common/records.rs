//! The record format of the device targets' inputs (device_link, device_feedback): records of
//! [kind u8][len u16 LE][body ...], a u16 length because a prediction chunk is longer than 255
//! bytes. A last record cut short keeps what it has.

/// The input's records, in order: (kind, body).
pub fn records(data: &[u8]) -> Vec<(u8, &[u8])> {
    let mut out = Vec::new();
    let mut rest = data;
    while rest.len() >= 3 {
        let (kind, len) = (rest[0], usize::from(u16::from_le_bytes([rest[1], rest[2]])));
        let body = &rest[3..(3 + len).min(rest.len())];
        out.push((kind, body));
        rest = &rest[3 + body.len()..];
    }
    out
}
