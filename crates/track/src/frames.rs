//! Moving coordinate systems, seed eq. (1)–(3) (skeleton).
