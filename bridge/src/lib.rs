//! twinsync UDP bridge (see later issues).
