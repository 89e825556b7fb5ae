//! Little-endian packed reading and writing, as `#pragma pack(1)` lays out libfranka's structs.
//! The robot's state is in doubles on protocol 5 and in floats on protocol 10: [`Reader::reals`]
//! and [`Writer::reals`] take the width the protocol gives.

/// Reads little-endian values from a slice the caller has sized (reads past the end give 0).
pub(super) struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub(super) fn new(b: &'a [u8]) -> Self {
        Self { b, at: 0 }
    }
    fn take<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0u8; N];
        if let Some(s) = self.b.get(self.at..self.at + N) {
            out.copy_from_slice(s);
        }
        self.at += N;
        out
    }
    pub(super) fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.take())
    }
    pub(super) fn u64(&mut self) -> u64 {
        u64::from_le_bytes(self.take())
    }
    pub(super) fn f64s<const N: usize>(&mut self) -> [f64; N] {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = f64::from_le_bytes(self.take());
        }
        out
    }
    /// `N` reals of 8 bytes (`wide`) or 4, as f64.
    pub(super) fn reals<const N: usize>(&mut self, wide: bool) -> [f64; N] {
        if wide {
            return self.f64s();
        }
        let mut out = [0.0; N];
        for v in &mut out {
            *v = f64::from(f32::from_le_bytes(self.take()));
        }
        out
    }
    pub(super) fn bool(&mut self) -> Option<bool> {
        match self.take::<1>()[0] {
            0 => Some(false),
            1 => Some(true),
            _ => None,
        }
    }
}

/// Writes little-endian values into a buffer of exactly the message's size.
pub(super) struct Writer<'a> {
    b: &'a mut [u8],
    pub(super) at: usize,
    /// Reals as f64 (protocol 5's state) or f32 (protocol 10's).
    wide: bool,
}

impl<'a> Writer<'a> {
    pub(super) fn new(b: &'a mut [u8], wide: bool) -> Self {
        Self { b, at: 0, wide }
    }
    fn put(&mut self, bytes: &[u8]) {
        self.b[self.at..self.at + bytes.len()].copy_from_slice(bytes);
        self.at += bytes.len();
    }
    pub(super) fn u8(&mut self, v: u8) {
        self.put(&[v]);
    }
    pub(super) fn u64(&mut self, v: u64) {
        self.put(&v.to_le_bytes());
    }
    /// One real at the writer's width (f32 rounds to nearest, as libfranka's `floatarray`).
    pub(super) fn real(&mut self, v: f64) {
        if self.wide {
            self.put(&v.to_le_bytes());
        } else {
            self.put(&(v as f32).to_le_bytes());
        }
    }
    pub(super) fn reals(&mut self, v: &[f64]) {
        for x in v {
            self.real(*x);
        }
    }
    /// 0/1 per joint as reals (`joint_contact`, `joint_collision`).
    pub(super) fn flags(&mut self, v: &[bool; 7]) {
        for b in v {
            self.real(if *b { 1.0 } else { 0.0 });
        }
    }
}
