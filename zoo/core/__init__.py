"""The small core every layer may use: errors, timing, atomic and durable writes, bounds against
the machine's memory, serving checks, results, figures, the cache folder. It imports nothing of zoo."""
