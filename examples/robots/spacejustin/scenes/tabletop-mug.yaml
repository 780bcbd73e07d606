# igmp scene: the table of cell tabletop-free-can with a mug (examples/objects/mug.obj) in the can's place, its handle turned to the robot's left.
name: tabletop-mug
robot_base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}
start:
  right_joint_1: -1.6580627893946132
  right_joint_2: 0.17453292519943295
  right_joint_3: -1.9198621771937625
  right_joint_4: -2.0071286397934789
  right_joint_5: -0.17453292519943295
  right_joint_6: 1.0471975511965976
  right_joint_7: 0
fingers: open
obstacles:
  - name: table_top
    box: {size: [0.8, 1.7, 0.04]}         # top at z = 0.80
    pose: {xyz: [0.7, 0, 0.78], rpy: [0, 0, 0]}
  - name: table_leg
    box: {size: [0.05, 0.05, 0.76]}
    pose: {xyz: [0.325, -0.825, 0.38], rpy: [0, 0, 0]}
  - name: table_leg
    box: {size: [0.05, 0.05, 0.76]}
    pose: {xyz: [0.325, 0.825, 0.38], rpy: [0, 0, 0]}
  - name: table_leg
    box: {size: [0.05, 0.05, 0.76]}
    pose: {xyz: [1.075, -0.825, 0.38], rpy: [0, 0, 0]}
  - name: table_leg
    box: {size: [0.05, 0.05, 0.76]}
    pose: {xyz: [1.075, 0.825, 0.38], rpy: [0, 0, 0]}
object:
  name: mug
  mesh: {file: ../../../objects/mug.obj}  # 0.095 m high, its bounding box centred on its frame
  pose: {xyz: [0.62, -0.5, 0.8475], rpy: [0, 0, 1.5707963267948966]}
