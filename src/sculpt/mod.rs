//! sculpt stage (in progress).
