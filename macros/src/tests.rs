//! Expansion tests, without a compiler in the loop.
