//! `#[derive_robot]`: parse the attribute, call kinodyn-codegen, map errors to spans.
