//! twinsync co-design core and agent (see later issues).
