<?xml version="1.0"?>
<!-- AIMBot: differential-drive base with a SICK LMS100 and an ASUS Xtion on a
     pan-tilt unit. Frames as on the original robot (REP-105):
     base_footprint -> base_link -> {laser, ptu -> ptu_attachment -> camera_link}.
     Sensor noise is a simulator setting, not a robot fact. -->
<robot name="aimbot">
  <!-- Facts URDF has no element for, read by hal/robot_description: the wheel
       encoders' counts per revolution and the base's hard limits (the
       drivers and the simulator enforce them; the controller plans within). -->
  <aimbot_base encoder_counts_per_rev="4000" max_linear_mps="0.6" max_angular_radps="1.2"
               max_linear_accel_mps2="1.0" max_angular_accel_radps2="3.0"/>
  <link name="base_footprint"/>
  <link name="base_link">
    <!-- Collision envelope used by the simulator: a cylinder around the whole
         robot including the camera mast (height 1.1 m, radius 0.30 m). -->
    <collision>
      <origin xyz="0 0 0.40" rpy="0 0 0"/>
      <geometry><cylinder radius="0.30" length="1.10"/></geometry>
    </collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
  </joint>

  <link name="left_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry></collision>
  </link>
  <link name="right_wheel">
    <collision><origin xyz="0 0 0" rpy="1.5707963 0 0"/>
      <geometry><cylinder radius="0.15" length="0.05"/></geometry></collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="left_wheel"/>
    <origin xyz="0 0.25 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/><child link="right_wheel"/>
    <origin xyz="0 -0.25 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>

  <!-- SICK LMS100, scan plane 0.30 m above the floor. -->
  <link name="laser"/>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/>
    <origin xyz="0.20 0 0.15" rpy="0 0 0"/>
  </joint>

  <!-- Pan-tilt unit: two hobby servos, 0.21 s per 60 degrees (4.99 rad/s). -->
  <link name="ptu"/>
  <joint name="ptu_joint" type="fixed">
    <parent link="base_link"/><child link="ptu"/>
    <origin xyz="0.0 0 0.85" rpy="0 0 0"/>
  </joint>
  <link name="ptu_attachment"/>
  <joint name="ptu_pan" type="revolute">
    <parent link="ptu"/><child link="ptu_attachment"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963" upper="1.5707963" effort="1.0" velocity="4.987"/>
  </joint>
  <link name="camera_link"/>
  <joint name="ptu_tilt" type="revolute">
    <parent link="ptu_attachment"/><child link="camera_link"/>
    <origin xyz="0.03 0 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.5235988" upper="0.5235988" effort="1.0" velocity="4.987"/>
  </joint>
  <!-- REP-103 optical frame: z forward, x right, y down. -->
  <link name="camera_optical_frame"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963 0 -1.5707963"/>
  </joint>
</robot>
