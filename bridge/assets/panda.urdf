<?xml version="1.0"?>
<!-- twinsync: the Franka Emika Panda drawn with primitives, joint origins from Franka's DH
     parameters. Written by bridge/assets/make_panda_urdf.py; MIT OR Apache-2.0. -->
<robot name="panda">
  <material name="arm"><color rgba="0.92 0.92 0.95 1"/></material>
  <material name="joint"><color rgba="0.25 0.25 0.3 1"/></material>
  <link name="panda_link0">
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.11" length="0.1"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.000000 0.000000 0.166500" rpy="0 0.000000 0.000000"/><geometry><cylinder radius="0.05" length="0.333000"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link1">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
  </link>
  <link name="panda_link2">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.000000 -0.158000 0.000000" rpy="0 1.570796 -1.570796"/><geometry><cylinder radius="0.05" length="0.316000"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link3">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.041250 0.000000 0.000000" rpy="0 1.570796 0.000000"/><geometry><cylinder radius="0.05" length="0.082500"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link4">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="-0.041250 0.192000 0.000000" rpy="0 1.570796 1.782423"/><geometry><cylinder radius="0.05" length="0.392762"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link5">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
  </link>
  <link name="panda_link6">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.044000 0.000000 0.000000" rpy="0 1.570796 0.000000"/><geometry><cylinder radius="0.05" length="0.088000"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link7">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.000000 0.000000 0.053500" rpy="0 0.000000 0.000000"/><geometry><cylinder radius="0.05" length="0.107000"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_link8">
    <visual><geometry><sphere radius="0.065"/></geometry><material name="joint"/></visual>
    <visual><origin xyz="0.000000 0.000000 0.051700" rpy="0 0.000000 0.000000"/><geometry><cylinder radius="0.05" length="0.103400"/></geometry><material name="arm"/></visual>
  </link>
  <link name="panda_hand_tcp">
    <visual><origin xyz="0 0 -0.05"/><geometry><box size="0.2 0.05 0.06"/></geometry><material name="joint"/></visual>
  </link>
  <joint name="panda_joint1" type="revolute"><parent link="panda_link0"/><child link="panda_link1"/><origin xyz="0.000000 0.000000 0.333000" rpy="0.000000 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint2" type="revolute"><parent link="panda_link1"/><child link="panda_link2"/><origin xyz="0.000000 0.000000 0.000000" rpy="-1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-1.7628" upper="1.7628" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint3" type="revolute"><parent link="panda_link2"/><child link="panda_link3"/><origin xyz="0.000000 -0.316000 0.000000" rpy="1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint4" type="revolute"><parent link="panda_link3"/><child link="panda_link4"/><origin xyz="0.082500 0.000000 0.000000" rpy="1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-3.0718" upper="-0.0698" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint5" type="revolute"><parent link="panda_link4"/><child link="panda_link5"/><origin xyz="-0.082500 0.384000 0.000000" rpy="-1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint6" type="revolute"><parent link="panda_link5"/><child link="panda_link6"/><origin xyz="0.000000 0.000000 0.000000" rpy="1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-0.0175" upper="3.7525" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint7" type="revolute"><parent link="panda_link6"/><child link="panda_link7"/><origin xyz="0.088000 0.000000 0.000000" rpy="1.570796 0.000000 0.000000"/><axis xyz="0 0 1"/><limit lower="-2.8973" upper="2.8973" effort="87" velocity="2.175"/></joint>
  <joint name="panda_joint8" type="fixed"><parent link="panda_link7"/><child link="panda_link8"/><origin xyz="0.000000 0.000000 0.107000" rpy="0.000000 0.000000 0.000000"/></joint>
  <joint name="panda_hand_tcp_joint" type="fixed"><parent link="panda_link8"/><child link="panda_hand_tcp"/><origin xyz="0 0 0.1034" rpy="0 0 -0.785398"/></joint>
</robot>
