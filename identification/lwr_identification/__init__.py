"""lwr_identification: identifies the dynamics of the arm (inertial parameters, joint friction,
torque-sensor offsets) from recordings, writes the result as a robot description, and validates
the arm FMU against recordings open loop. scripts/identify and scripts/validate_fmu.py run it."""
