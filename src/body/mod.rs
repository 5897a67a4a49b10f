//! body stage (in progress).
