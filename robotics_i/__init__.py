"""robotics_i: verified solvers for a Robotics I written exam (9 January 2015)."""
