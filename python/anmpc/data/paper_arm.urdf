<?xml version="1.0"?>
<!-- The paper's two-link arm (Table II), written by anmpc.robot.paper_arm_urdf(). -->
<robot name="paper_arm">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="10.0" velocity="10.0"/>
    <dynamics damping="0.039" friction="0.0"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.0404 0 0" rpy="0 0 0"/>
      <mass value="0.99"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0116" iyz="0.0" izz="0.0116"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.243 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="6.0" velocity="10.0"/>
    <dynamics damping="0.035" friction="0.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.0911 0 0" rpy="0 0 0"/>
      <mass value="0.687"/>
      <inertia ixx="0.0" ixy="0.0" ixz="0.0" iyy="0.0116" iyz="0.0" izz="0.0116"/>
    </inertial>
  </link>
</robot>
