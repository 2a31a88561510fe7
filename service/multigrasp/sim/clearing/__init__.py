"""The clearing benchmark (paper Sec. VI, Table II) in simulation, end to end through the service."""
