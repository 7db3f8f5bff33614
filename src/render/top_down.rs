//! placeholder (top-down view, next commit)
