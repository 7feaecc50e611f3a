<!-- A musculoskeletal index finger written for libtendon's tests (SI units: m, s, N).

     Four finger joints, as in the common hand models: MCP flexion and MCP
     abduction (two hinges on the proximal phalanx), PIP and DIP flexion. The
     finger points along +x at qpos0, the palm faces -z (palmar), +y is radial.
     Positive angles flex (toward -z) and abduct (toward +y).

     Seven muscles on spatial tendons: the extrinsic flexors FDS and FDP, the
     extensors EDC and EIP, and the intrinsics LU (lumbrical), RI and UI
     (radial and ulnar interosseous). Their paths run through via sites and
     wrap a sphere at the MCP and cylinders at the PIP and DIP, on the side a
     sidesite names (palmar for flexors, dorsal for extensors); LU also wraps
     the MCP sphere radially-palmar and crosses to the dorsal side of the PIP.

     The rest of the model makes the extraction work for its indices: a free
     body ("object", 7 qpos, 6 dofs) comes first and the hand hangs on a ball
     joint ("wrist", 4 qpos, 3 dofs), so the finger's qpos and dof addresses
     differ, and the extrinsic tendons cross the wrist as well. -->
<mujoco model="index_finger">
  <compiler angle="degree" autolimits="true"/>
  <option gravity="0 0 0" timestep="0.002"/>
  <default>
    <geom contype="0" conaffinity="0" density="1100"/>
    <default class="bone"><geom type="capsule" size="0.007" rgba="0.9 0.88 0.8 1"/></default>
    <default class="wrap"><geom rgba="0.5 0.5 0.9 0.3"/></default>
    <site size="0.0015"/>
    <muscle ctrlrange="0 1"/>
    <tendon width="0.001"/>
  </default>
  <worldbody>
    <body name="object" pos="0.05 0 -0.06">
      <freejoint name="object"/>
      <geom type="sphere" size="0.02"/>
    </body>
    <body name="forearm" pos="-0.08 0 0">
      <geom class="bone" fromto="-0.25 0 0 -0.01 0 0" size="0.015"/>
      <site name="FDS_origin" pos="-0.20 0.004 -0.014"/>
      <site name="FDP_origin" pos="-0.20 -0.002 -0.016"/>
      <site name="EDC_origin" pos="-0.20 0 0.015"/>
      <site name="EIP_origin" pos="-0.17 -0.008 0.014"/>
      <site name="flexor_retinaculum" pos="-0.02 0 -0.013"/>
      <site name="extensor_retinaculum" pos="-0.02 0 0.013"/>
      <body name="hand">
        <joint name="wrist" type="ball" range="0 60"/>
        <geom class="bone" fromto="0.005 0 0 0.07 0 0" size="0.009"/>
        <!-- the wrist: flexors bend over its palmar side, extensors over its dorsal side -->
        <geom name="wrist_wrap" class="wrap" type="cylinder" pos="0 0 0" zaxis="0 1 0" size="0.011 0.02"/>
        <site name="wrist_palmar_side" pos="0 0 -0.03"/>
        <site name="wrist_dorsal_side" pos="0 0 0.03"/>
        <site name="FDS_palm" pos="0.066 0.002 -0.0075"/>
        <site name="FDP_palm" pos="0.066 -0.001 -0.0078"/>
        <site name="EDC_hand" pos="0.062 0 0.012"/>
        <site name="EIP_hand" pos="0.060 -0.003 0.012"/>
        <site name="LU_origin" pos="0.045 0.004 -0.015"/>
        <site name="LU_palm" pos="0.068 0.008 -0.012"/>
        <site name="RI_origin" pos="0.035 0.016 -0.002"/>
        <site name="UI_origin" pos="0.035 -0.016 -0.004"/>
        <body name="proximal" pos="0.08 0 0">
          <joint name="mcp_flexion" axis="0 1 0" range="-20 90"/>
          <joint name="mcp_abduction" axis="0 0 1" range="-25 25"/>
          <geom class="bone" fromto="0.004 0 0 0.041 0 0"/>
          <!-- the metacarpal head: every tendon that crosses the MCP wraps it -->
          <geom name="mcp_sphere" class="wrap" type="sphere" size="0.0085"/>
          <site name="mcp_palmar_side" pos="0 0 -0.02"/>
          <site name="mcp_dorsal_side" pos="0 0 0.02"/>
          <site name="mcp_radial_palmar_side" pos="0 0.014 -0.014"/>
          <geom name="pip_wrap" class="wrap" type="cylinder" pos="0.045 0 0" zaxis="0 1 0" size="0.0065 0.008"/>
          <site name="pip_palmar_side" pos="0.045 0 -0.015"/>
          <site name="pip_dorsal_side" pos="0.045 0 0.015"/>
          <site name="FDS_p1" pos="0.014 0.001 -0.0072"/>
          <site name="FDS_p2" pos="0.032 0.001 -0.0055"/>
          <site name="FDP_p1" pos="0.014 -0.001 -0.0076"/>
          <site name="FDP_p2" pos="0.032 -0.001 -0.0058"/>
          <site name="EDC_p1" pos="0.012 0 0.0092"/>
          <site name="EDC_p2" pos="0.035 0 0.0085"/>
          <site name="EIP_p1" pos="0.012 -0.002 0.0092"/>
          <site name="EIP_p2" pos="0.035 -0.0015 0.0086"/>
          <site name="LU_p1" pos="0.014 0.008 -0.004"/>
          <site name="LU_p2" pos="0.030 0.006 0.006"/>
          <site name="RI_insertion" pos="0.010 0.0075 -0.003"/>
          <site name="UI_insertion" pos="0.010 -0.0075 -0.004"/>
          <body name="middle" pos="0.045 0 0">
            <joint name="pip_flexion" axis="0 1 0" range="0 110"/>
            <geom class="bone" fromto="0.003 0 0 0.023 0 0" size="0.006"/>
            <geom name="dip_wrap" class="wrap" type="cylinder" pos="0.026 0 0" zaxis="0 1 0" size="0.005 0.007"/>
            <site name="dip_palmar_side" pos="0.026 0 -0.012"/>
            <site name="dip_dorsal_side" pos="0.026 0 0.012"/>
            <site name="FDS_insertion" pos="0.011 0.001 -0.0052"/>
            <site name="FDP_m1" pos="0.010 -0.001 -0.0056"/>
            <site name="FDP_m2" pos="0.016 -0.001 -0.0042"/>
            <site name="EDC_m1" pos="0.008 0 0.0068"/>
            <site name="EDC_m2" pos="0.019 0 0.0064"/>
            <site name="EIP_insertion" pos="0.006 -0.001 0.0068"/>
            <site name="LU_m1" pos="0.009 0.002 0.0068"/>
            <site name="LU_m2" pos="0.019 0.001 0.0063"/>
            <body name="distal" pos="0.026 0 0">
              <joint name="dip_flexion" axis="0 1 0" range="0 80"/>
              <geom class="bone" fromto="0.002 0 0 0.016 0 0" size="0.005"/>
              <site name="FDP_insertion" pos="0.008 -0.001 -0.0042"/>
              <site name="EDC_insertion" pos="0.005 0 0.0052"/>
              <site name="LU_insertion" pos="0.004 0.001 0.0052"/>
              <site name="fingertip" pos="0.021 0 -0.001" size="0.002"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="FDS_tendon">
      <site site="FDS_origin"/>
      <site site="flexor_retinaculum"/>
      <geom geom="wrist_wrap" sidesite="wrist_palmar_side"/>
      <site site="FDS_palm"/>
      <geom geom="mcp_sphere" sidesite="mcp_palmar_side"/>
      <site site="FDS_p1"/>
      <site site="FDS_p2"/>
      <geom geom="pip_wrap" sidesite="pip_palmar_side"/>
      <site site="FDS_insertion"/>
    </spatial>
    <spatial name="FDP_tendon">
      <site site="FDP_origin"/>
      <site site="flexor_retinaculum"/>
      <geom geom="wrist_wrap" sidesite="wrist_palmar_side"/>
      <site site="FDP_palm"/>
      <geom geom="mcp_sphere" sidesite="mcp_palmar_side"/>
      <site site="FDP_p1"/>
      <site site="FDP_p2"/>
      <geom geom="pip_wrap" sidesite="pip_palmar_side"/>
      <site site="FDP_m1"/>
      <site site="FDP_m2"/>
      <geom geom="dip_wrap" sidesite="dip_palmar_side"/>
      <site site="FDP_insertion"/>
    </spatial>
    <spatial name="EDC_tendon">
      <site site="EDC_origin"/>
      <site site="extensor_retinaculum"/>
      <geom geom="wrist_wrap" sidesite="wrist_dorsal_side"/>
      <site site="EDC_hand"/>
      <geom geom="mcp_sphere" sidesite="mcp_dorsal_side"/>
      <site site="EDC_p1"/>
      <site site="EDC_p2"/>
      <geom geom="pip_wrap" sidesite="pip_dorsal_side"/>
      <site site="EDC_m1"/>
      <site site="EDC_m2"/>
      <geom geom="dip_wrap" sidesite="dip_dorsal_side"/>
      <site site="EDC_insertion"/>
    </spatial>
    <spatial name="EIP_tendon">
      <site site="EIP_origin"/>
      <site site="extensor_retinaculum"/>
      <geom geom="wrist_wrap" sidesite="wrist_dorsal_side"/>
      <site site="EIP_hand"/>
      <geom geom="mcp_sphere" sidesite="mcp_dorsal_side"/>
      <site site="EIP_p1"/>
      <site site="EIP_p2"/>
      <geom geom="pip_wrap" sidesite="pip_dorsal_side"/>
      <site site="EIP_insertion"/>
    </spatial>
    <spatial name="LU_tendon">
      <site site="LU_origin"/>
      <site site="LU_palm"/>
      <geom geom="mcp_sphere" sidesite="mcp_radial_palmar_side"/>
      <site site="LU_p1"/>
      <site site="LU_p2"/>
      <geom geom="pip_wrap" sidesite="pip_dorsal_side"/>
      <site site="LU_m1"/>
      <site site="LU_m2"/>
      <geom geom="dip_wrap" sidesite="dip_dorsal_side"/>
      <site site="LU_insertion"/>
    </spatial>
    <spatial name="RI_tendon">
      <site site="RI_origin"/>
      <geom geom="mcp_sphere"/>
      <site site="RI_insertion"/>
    </spatial>
    <spatial name="UI_tendon">
      <site site="UI_origin"/>
      <geom geom="mcp_sphere"/>
      <site site="UI_insertion"/>
    </spatial>
  </tendon>
  <actuator>
    <muscle name="FDS" tendon="FDS_tendon" lengthrange="0.29 0.35" force="-1" scale="610000"/>
    <muscle name="FDP" tendon="FDP_tendon" lengthrange="0.30 0.37" force="60"/>
    <muscle name="EDC" tendon="EDC_tendon" lengthrange="0.345 0.40" force="-1" scale="1160000"/>
    <muscle name="EIP" tendon="EIP_tendon" lengthrange="0.29 0.34" force="25"/>
    <muscle name="LU" tendon="LU_tendon" lengthrange="0.094 0.142" force="8"/>
    <muscle name="RI" tendon="RI_tendon" lengthrange="0.041 0.061" force="-1" scale="31000"/>
    <muscle name="UI" tendon="UI_tendon" lengthrange="0.040 0.062" force="20"/>
  </actuator>
</mujoco>
