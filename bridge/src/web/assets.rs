//! The files the twin's page is made of, embedded in the binary: no CDN, nothing fetched.
//! `twin.js` is three.js, urdf-loader and the page's own script (`bridge/web/src/`), bundled by
//! esbuild from the npm packages pinned in `bridge/web/package-lock.json`
//! (`npm ci && npm run build` in `bridge/web` writes it; `.ci/run` checks it is reproduced).

/// The Panda's robot description (ours: joint origins from Franka's DH parameters, links drawn
/// as primitives; written by `bridge/assets/make_panda_urdf.py`; MIT OR Apache-2.0).
pub const PANDA_URDF: &str = include_str!("../../assets/panda.urdf");

/// One file of the page.
#[derive(Debug, Clone, Copy)]
pub struct Asset {
    /// Its path on the server.
    pub path: &'static str,
    /// Its content type.
    pub content_type: &'static str,
    /// Its bytes.
    pub body: &'static [u8],
}

/// Every file the page serves.
pub const ASSETS: [Asset; 5] = [
    Asset { path: "/", content_type: "text/html; charset=utf-8", body: include_bytes!("../../web/index.html") },
    Asset {
        path: "/twin.js",
        content_type: "text/javascript; charset=utf-8",
        body: include_bytes!("../../web/dist/twin.js"),
    },
    Asset {
        path: "/LICENSES.txt",
        content_type: "text/plain; charset=utf-8",
        body: include_bytes!("../../web/dist/LICENSES.txt"),
    },
    Asset { path: "/panda.urdf", content_type: "application/xml", body: PANDA_URDF.as_bytes() },
    Asset { path: "/favicon.ico", content_type: "image/x-icon", body: b"" },
];

/// The file at `path` (query string ignored).
pub fn find(path: &str) -> Option<&'static Asset> {
    let path = path.split('?').next().unwrap_or(path);
    let path = if path == "/index.html" { "/" } else { path };
    ASSETS.iter().find(|a| a.path == path)
}
