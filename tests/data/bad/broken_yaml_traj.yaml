joint_names: [joint1, joint2
points: [
