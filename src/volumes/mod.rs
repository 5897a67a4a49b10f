//! volumes stage (in progress).
