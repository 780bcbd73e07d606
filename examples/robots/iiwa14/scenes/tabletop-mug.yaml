# igmp scene: a mug (examples/objects/mug.obj, handle along its x axis) on the table 0.72 m in front of the robot, its handle turned to the robot's left.
name: tabletop-mug
robot_base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}   # world_T_root of the URDF
start:                       # arm joint values (rad) by joint name; hand above the table, palm down
  iiwa_joint_1: 1.0
  iiwa_joint_2: 0.3
  iiwa_joint_3: 0.0
  iiwa_joint_4: -1.6
  iiwa_joint_5: 0.0
  iiwa_joint_6: 0.9
  iiwa_joint_7: 0.0
fingers: open                # the hand starts at its open pre-shape
obstacles:
  - name: table
    box: {size: [1.4, 1.6, 0.05]}          # top at z = 0, x from -0.3 to 1.1, y from -0.8 to 0.8
    pose: {xyz: [0.4, 0, -0.025], rpy: [0, 0, 0]}
object:
  name: mug
  mesh: {file: ../../../objects/mug.obj}  # 0.095 m high, its bounding box centred on its frame
  pose: {xyz: [0.72, 0, 0.0475], rpy: [0, 0, 1.5707963267948966]}
