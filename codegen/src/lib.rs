//! kinodyn's generator.
#![warn(missing_docs)]
