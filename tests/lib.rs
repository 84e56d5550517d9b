//! Shared helpers for kinodyn's cross-crate tests.
