<mujoco model="seatC">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.001" gravity="0 0 0" integrator="RK4">
    <flag contact="disable"/>
  </option>

  <size nuser_tendon="18"/>

  <worldbody>
    <site name="R1"/>
    <site name="R2" pos="0 0 0.1"/>
    <site name="D" pos="0.65 0 -0.25"/>
    <body name="leaf1_1" pos="0.0375 0 0">
      <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
      <joint name="hinge_leaf1_1" stiffness="5981.33" axis="0 -1 0"/>
      <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
      <site name="L1_1" pos="0.0375 0 0"/>
      <site name="leaf1_1_end" pos="0.0375 0 0"/>
      <body name="leaf1_2" pos="0.075 0 0">
        <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
        <joint name="hinge_leaf1_2" stiffness="5981.33" axis="0 -1 0"/>
        <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
        <site name="L1_2" pos="0.0375 0 0"/>
        <site name="leaf1_2_end" pos="0.0375 0 0"/>
        <body name="leaf1_3" pos="0.075 0 0">
          <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
          <joint name="hinge_leaf1_3" stiffness="5981.33" axis="0 -1 0"/>
          <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
          <site name="L1_3" pos="0.0375 0 0"/>
          <site name="leaf1_3_end" pos="0.0375 0 0"/>
          <body name="leaf1_4" pos="0.075 0 0">
            <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
            <joint name="hinge_leaf1_4" stiffness="5981.33" axis="0 -1 0"/>
            <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
            <site name="L1_4" pos="0.0375 0 0"/>
            <site name="leaf1_4_end" pos="0.0375 0 0"/>
            <body name="leaf1_5" pos="0.075 0 0">
              <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
              <joint name="hinge_leaf1_5" stiffness="5981.33" axis="0 -1 0"/>
              <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
              <site name="L1_5" pos="0.0375 0 0"/>
              <site name="leaf1_5_end" pos="0.0375 0 0"/>
              <body name="leaf1_6" pos="0.075 0 0">
                <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
                <joint name="hinge_leaf1_6" stiffness="5981.33" axis="0 -1 0"/>
                <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                <site name="L1_6" pos="0.0375 0 0"/>
                <site name="leaf1_6_end" pos="0.0375 0 0"/>
                <body name="leaf1_7" pos="0.075 0 0">
                  <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
                  <joint name="hinge_leaf1_7" stiffness="5981.33" axis="0 -1 0"/>
                  <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                  <site name="L1_7" pos="0.0375 0 0"/>
                  <site name="leaf1_7_end" pos="0.0375 0 0"/>
                  <body name="leaf1_8" pos="0.075 0 0">
                    <inertial pos="0.0375 0 0" mass="1.31464" diaginertia="0.000294975 0.000294975 0.000294975"/>
                    <joint name="hinge_leaf1_8" stiffness="5981.33" axis="0 -1 0"/>
                    <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                    <site name="T1" pos="0.0375 0 0"/>
                    <site name="leaf1_8_end" pos="0.0375 0 0"/>
                    <body name="frame1" pos="0.0375 0 0">
                      <inertial pos="0.05 0 0.05" mass="88" diaginertia="8.8e-05 8.8e-05 8.8e-05"/>
                      <joint name="hinge_frame1" axis="0 -1 0"/>
                      <geom size="0.0026 0.0353553" pos="0.025 0 0.025" quat="0.382683 0 -0.92388 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                      <geom size="0.0065" pos="0.05 0 0.05" contype="0" conaffinity="0" rgba="0.8 0.3 0.3 1" mass="0"/>
                      <site name="S" pos="0.05 0 0.05"/>
                      <site name="frame1_end" pos="0.05 0 0.05"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="leaf2_1" pos="0.0375 0 0.1">
      <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
      <joint name="hinge_leaf2_1" stiffness="5981.33" axis="0 -1 0"/>
      <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
      <site name="L2_1" pos="0.0375 0 0"/>
      <site name="leaf2_1_end" pos="0.0375 0 0"/>
      <body name="leaf2_2" pos="0.075 0 0">
        <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
        <joint name="hinge_leaf2_2" stiffness="5981.33" axis="0 -1 0"/>
        <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
        <site name="L2_2" pos="0.0375 0 0"/>
        <site name="leaf2_2_end" pos="0.0375 0 0"/>
        <body name="leaf2_3" pos="0.075 0 0">
          <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
          <joint name="hinge_leaf2_3" stiffness="5981.33" axis="0 -1 0"/>
          <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
          <site name="L2_3" pos="0.0375 0 0"/>
          <site name="leaf2_3_end" pos="0.0375 0 0"/>
          <body name="leaf2_4" pos="0.075 0 0">
            <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
            <joint name="hinge_leaf2_4" stiffness="5981.33" axis="0 -1 0"/>
            <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
            <site name="L2_4" pos="0.0375 0 0"/>
            <site name="leaf2_4_end" pos="0.0375 0 0"/>
            <body name="leaf2_5" pos="0.075 0 0">
              <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
              <joint name="hinge_leaf2_5" stiffness="5981.33" axis="0 -1 0"/>
              <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
              <site name="L2_5" pos="0.0375 0 0"/>
              <site name="leaf2_5_end" pos="0.0375 0 0"/>
              <body name="leaf2_6" pos="0.075 0 0">
                <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
                <joint name="hinge_leaf2_6" stiffness="5981.33" axis="0 -1 0"/>
                <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                <site name="L2_6" pos="0.0375 0 0"/>
                <site name="leaf2_6_end" pos="0.0375 0 0"/>
                <body name="leaf2_7" pos="0.075 0 0">
                  <inertial pos="0.0375 0 0" mass="0.62928" diaginertia="0.000294975 0.000294975 0.000294975"/>
                  <joint name="hinge_leaf2_7" stiffness="5981.33" axis="0 -1 0"/>
                  <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                  <site name="L2_7" pos="0.0375 0 0"/>
                  <site name="leaf2_7_end" pos="0.0375 0 0"/>
                  <body name="leaf2_8" pos="0.075 0 0">
                    <inertial pos="0.0375 0 0" mass="1.31464" diaginertia="0.000294975 0.000294975 0.000294975"/>
                    <joint name="hinge_leaf2_8" stiffness="5981.33" axis="0 -1 0"/>
                    <geom size="0.0026 0.01875" pos="0.01875 0 0" quat="0.707107 0 -0.707107 0" type="capsule" contype="0" conaffinity="0" rgba="0.6 0.6 0.65 1" mass="0"/>
                    <site name="T2" pos="0.0375 0 0"/>
                    <site name="leaf2_8_end" pos="0.0375 0 0"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <spatial name="link_frame2" springlength="0.0707107">
      <site site="S"/>
      <site site="T2"/>
    </spatial>
    <spatial name="link_frame3" springlength="0.1">
      <site site="T1"/>
      <site site="T2"/>
    </spatial>
    <spatial name="damper" width="0.005" rgba="0.2 0.4 0.9 1" springlength="0.3" user="4 800 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0">
      <site site="D"/>
      <site site="S"/>
    </spatial>
    <spatial name="stops" width="0.005" rgba="0.9 0.5 0.1 1" springlength="0.3" user="2 1 0.412574 0.0251476 0.8 0.0103245 0.0103245 1000000 1000000 0 0 0 0 0 0 0 0 0">
      <site site="D"/>
      <site site="S"/>
    </spatial>
  </tendon>

  <equality>

    <tendon name="closure_frame2" tendon1="link_frame2" polycoef="0 0 0 0 0" solref="1e-06" solimp="0.9999 0.9999"/>

    <tendon name="closure_frame3" tendon1="link_frame3" polycoef="0 0 0 0 0" solref="1e-06" solimp="0.9999 0.9999"/>
  </equality>

  <sensor>

    <tendonpos tendon="damper" name="damper_length"/>

    <tendonvel tendon="damper" name="damper_rate"/>

    <tendonpos tendon="stops" name="stops_length"/>

    <tendonvel tendon="stops" name="stops_rate"/>
    <framepos objtype="site" objname="S" name="seat_pos"/>
    <framelinvel objtype="site" objname="S" name="seat_vel"/>
    <framelinacc objtype="site" objname="S" name="seat_acc"/>
    <jointpos joint="hinge_leaf1_1" name="angle"/>
    <jointvel joint="hinge_leaf1_1" name="angle_rate"/>
  </sensor>

  <custom>
    <numeric name="sms_mj" size="24" data="7263105 1 1 9.81 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
  </custom>
</mujoco>
