//! Code limits (placeholder).
