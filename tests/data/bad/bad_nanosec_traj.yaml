joint_names: [joint1, joint2, joint3, joint4]
points:
  - positions: [0, 0, 0, 0]
    velocities: [0, 0, 0, 0]
    accelerations: [0, 0, 0, 0]
    time_from_start: {sec: 0, nanosec: 2000000000}
