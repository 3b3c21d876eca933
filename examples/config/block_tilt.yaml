# hfvc_controller configuration of the block-tilt task (Hou & Mason, ICRA 2019, section VI) on an
# ABB IRB120 with an ATI Mini-40 behind a Net F/T box. Run it with
#   hfvc_controller --config examples/config/block_tilt.yaml [--robot-address IP]
# `hfvc demo block-tilt` generates the same file with the simulated cell's loopback ports
# (OUT/controller.yaml); see docs/demo.md. Units: SI (m, kg, N, rad, s) unless a key says _deg.
robot:
  address: 192.168.125.1   # the IRC5: the only source EGM accepts, and the RWS host
  bind_address: 0.0.0.0
  egm_port: 6510           # the UdpUc device's remote port
  rws_port: 80
  urdf: ""                 # "" = the IRB120 URDF built in (examples/models/irb120.urdf)
sensor:
  type: rdt                # Net F/T over UDP (or can-udp)
  host: 192.168.1.1
  port: 49152
  counts_per_force: 1000000
  counts_per_torque: 1000000
  tool:                    # the authors' finger tool (reference/controller.md section 4)
    sensor_T_tool: {position: [0, 0, 0.0927], quaternion_wxyz: [0, 0.70710678, 0.70710678, 0]}
    bias: [0.8, -0.5, 1.2, 0.02, -0.015, 0.005]     # measure yours at rest (S frame, N and Nm)
    gravity: [0, 0, -1.84428]                       # tool weight in W [N]
    center_of_mass: [-0.00054, -0.000007, 0.0761]   # in T [m]
limits:                    # the block sits in front of the robot at x = 0.35 m, y = 0
  workspace_min: [0.1, -0.3, -0.02]
  workspace_max: [0.7, 0.3, 0.5]
realtime: {enabled: true}
run:
  log: block_tilt_controller.csv
  max_duration_s: 12       # a tilt that has not finished by then is stopped (a stall)
task:
  name: block-tilt
  strategy: hybrid         # hybrid (the paper) | velocity (planned arc) | force (planned force)
  edge_m: 0.075            # the block as modeled
  mass_kg: 0.5
  mu_table: 0.8
  mu_finger: 0.8
  pivot_x_m: 0.3875        # midpoint of the pivot edge (the block's bottom edge on its +x face)
  pivot_y_m: 0.0
  pivot_z_m: 0.002         # table top plus 2 mm of cloth
  finger_radius_m: 0.005
  min_normal_force_n: 12   # least finger normal force the plan keeps at 0 deg, falling
  final_normal_force_n: 1.5 # linearly to this at 45 deg (then the block's weight tips it on)
  rate_rad_s: 0.4          # planned tilting speed
  start_ramp_s: 0.5        # hybrid, force: the speed ramps up from 0 over this long after the touch
  target_tilt_deg: 88      # the task finishes here (by the estimate from the hand position)
  approach_speed_m_s: 0.01 # start above the hand point; move down until the finger touches
  contact_force_n: 2
  press_m: 0.002           # velocity strategy: arc radius this much inside the top face
  slide_start_deg: 55      # hybrid: from this tilt the finger slides toward the face's far edge
  slide_speed_m_s: 0.05    # ... at this speed
  slide_to_edge: 0.75      # ... until it is this many edge lengths from the pivot edge
  slide_normal_force_n: 0.3 # least finger normal force the sliding plan keeps
