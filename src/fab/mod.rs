//! fab stage (in progress).
