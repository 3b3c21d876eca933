# The block-tilting set-up of examples/scenes/block_tilting_com.json, as YAML (the same keys;
# docs/model.md "Scene files"): a 75 mm, 0.5 kg cube on its pivot edge, gravity at its centre.
format: hfvc-scene-1
name: block_tilting_com
gravity: [0, 0, -9.8]
objects:
  - name: block
    mass: 0.5
    position: [0.0375, 0, 0]      # object frame O on the pivot edge
    orientation: [1, 0, 0, 0]     # w, x, y, z
    com: [-0.0375, 0, 0.0375]
robot: {name: hand, velocity: linear, mass: 0.3, position: [0.03, 0, 0.075]}
contacts:
  - name: hand
    body: block
    other: hand
    points: [[-0.0075, 0, 0.075]] # 0.1 L inside the pivot edge, on the top face
    frame: body
    normal: [0, 0, -1]
    mu: 0.8
    cone_sides: 6
    min_normal_force: 10          # N
  - name: table
    body: block
    points: [[0, 0.0375, 0], [0, -0.0375, 0]]
    normal: [0, 0, 1]
    mu: 0.8
    cone_sides: 6
goal:
  - {body: block, type: rotation, axis_point: [0.0375, 0, 0], axis: [0, 1, 0], rate: 0.5}
