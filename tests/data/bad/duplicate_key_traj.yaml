joint_names: [joint1]
joint_names: [joint2]
points:
  - positions: [0]
    time_from_start: {sec: 0, nanosec: 0}
