# The robot's posture when a world is loaded (radians): the arm tucked,
# hand 0.35 m ahead at 0.94 m pointing down (motion.yaml's rest posture), clear of every fixture.
# Joints not named start at zero.
arm_1: 0.0
arm_2: -1.5
arm_3: 0.0
arm_4: 2.1
arm_5: 0.0
arm_6: 1.3
arm_7: 0.0
