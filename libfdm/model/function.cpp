// Placeholder replaced by the function compiler.
