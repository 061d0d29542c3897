<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of LwrArm by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="LwrArm" guid="{e5b7f974-983f-aeef-9d44-d643bdbeaf14}" description="KUKA LWR 4+ seven-axis arm: exact minimal-coordinate rigid-body dynamics of the serial-link port-based model (links and joints exchanging twists and wrenches), with joint friction and joint-limit walls, integrated by SUNDIALS (CVODE, ARKODE) or fixed-step Runge-Kutta." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="LwrArm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Angle" description="joint angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="AngularVelocity" description="angular velocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </SimpleType>
    <SimpleType name="Torque" description="moment of a force">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Force" description="force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Position" description="position">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Velocity" description="velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Energy" description="energy">
      <Real quantity="Energy" unit="J"/>
    </SimpleType>
    <SimpleType name="Power" description="power">
      <Real quantity="Power" unit="W"/>
    </SimpleType>
    <SimpleType name="RotationalDamping" description="viscous damping of a rotation">
      <Real quantity="RotationalDampingConstant" unit="N.m.s/rad"/>
    </SimpleType>
    <SimpleType name="Solver" description="integration method inside the FMU">
      <Enumeration>
        <Item name="cvode_bdf" value="0" description="CVODE BDF, variable order 1-5, dense Newton (stiff)"/>
        <Item name="cvode_adams" value="1" description="CVODE Adams-Moulton, variable order (non-stiff)"/>
        <Item name="arkode_erk" value="2" description="ARKODE adaptive explicit Runge-Kutta (Cash-Karp 4(5))"/>
        <Item name="arkode_dirk" value="3" description="ARKODE adaptive diagonally implicit Runge-Kutta, dense Newton"/>
        <Item name="rk4" value="4" description="classical Runge-Kutta 4, fixed step (as in the 2017 report)"/>
        <Item name="euler" value="5" description="explicit Euler, fixed step (as in the 2017 report)"/>
        <Item name="ros34pw2" value="6" description="adaptive Rosenbrock-W ROS34PW2, order 3, linearly implicit in the joint friction, walls and contacts"/>
        <Item name="ck45_ros34pw2" value="7" description="adaptive Cash-Karp 4(5), switching to ROS34PW2 where joint friction, walls or contacts are stiff"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state changes of the instance (initialization, termination, reset)"/>
    <Category name="logStatusWarning" description="messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="messages of calls returning fmi2Error (always sent)"/>
    <Category name="logStatusFatal" description="messages of calls returning fmi2Fatal (always sent)"/>
    <Category name="logAll" description="every category"/>
    <Category name="logSolver" description="integrator statistics after every communication step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="link[1].t[1]" valueReference="1" description="collision moment on link 1 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="link[1].t[2]" valueReference="2" description="collision moment on link 1 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="link[1].t[3]" valueReference="3" description="collision moment on link 1 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="link[1].f[1]" valueReference="4" description="collision force on link 1 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="link[1].f[2]" valueReference="5" description="collision force on link 1 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="link[1].f[3]" valueReference="6" description="collision force on link 1 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="link[2].t[1]" valueReference="7" description="collision moment on link 2 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="link[2].t[2]" valueReference="8" description="collision moment on link 2 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="link[2].t[3]" valueReference="9" description="collision moment on link 2 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="link[2].f[1]" valueReference="10" description="collision force on link 2 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="link[2].f[2]" valueReference="11" description="collision force on link 2 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="link[2].f[3]" valueReference="12" description="collision force on link 2 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="link[3].t[1]" valueReference="13" description="collision moment on link 3 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="link[3].t[2]" valueReference="14" description="collision moment on link 3 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="link[3].t[3]" valueReference="15" description="collision moment on link 3 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="link[3].f[1]" valueReference="16" description="collision force on link 3 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="link[3].f[2]" valueReference="17" description="collision force on link 3 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="link[3].f[3]" valueReference="18" description="collision force on link 3 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="link[4].t[1]" valueReference="19" description="collision moment on link 4 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="link[4].t[2]" valueReference="20" description="collision moment on link 4 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="link[4].t[3]" valueReference="21" description="collision moment on link 4 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="link[4].f[1]" valueReference="22" description="collision force on link 4 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="link[4].f[2]" valueReference="23" description="collision force on link 4 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="link[4].f[3]" valueReference="24" description="collision force on link 4 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="link[5].t[1]" valueReference="25" description="collision moment on link 5 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="link[5].t[2]" valueReference="26" description="collision moment on link 5 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="link[5].t[3]" valueReference="27" description="collision moment on link 5 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="link[5].f[1]" valueReference="28" description="collision force on link 5 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="link[5].f[2]" valueReference="29" description="collision force on link 5 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="link[5].f[3]" valueReference="30" description="collision force on link 5 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="link[6].t[1]" valueReference="31" description="collision moment on link 6 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="link[6].t[2]" valueReference="32" description="collision moment on link 6 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="link[6].t[3]" valueReference="33" description="collision moment on link 6 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="link[6].f[1]" valueReference="34" description="collision force on link 6 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="link[6].f[2]" valueReference="35" description="collision force on link 6 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="link[6].f[3]" valueReference="36" description="collision force on link 6 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="link[7].t[1]" valueReference="37" description="collision moment on link 7 about its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="link[7].t[2]" valueReference="38" description="collision moment on link 7 about its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="link[7].t[3]" valueReference="39" description="collision moment on link 7 about its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="link[7].f[1]" valueReference="40" description="collision force on link 7 at its CoM, CoM frame axis 1" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="link[7].f[2]" valueReference="41" description="collision force on link 7 at its CoM, CoM frame axis 2" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="link[7].f[3]" valueReference="42" description="collision force on link 7 at its CoM, CoM frame axis 3" causality="input" variability="continuous">
      <Real declaredType="Force" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="tau[1]" valueReference="43" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="tau[2]" valueReference="44" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="tau[3]" valueReference="45" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="tau[4]" valueReference="46" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="tau[5]" valueReference="47" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="tau[6]" valueReference="48" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="tau[7]" valueReference="49" description="joint torque of the actuator, about the joint axis" causality="input" variability="continuous">
      <Real declaredType="Torque" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="q[1]" valueReference="101" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="q[2]" valueReference="102" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="q[3]" valueReference="103" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="q[4]" valueReference="104" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="q[5]" valueReference="105" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="q[6]" valueReference="106" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="q[7]" valueReference="107" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="qd[1]" valueReference="111" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="qd[2]" valueReference="112" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="qd[3]" valueReference="113" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="qd[4]" valueReference="114" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="qd[5]" valueReference="115" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="qd[6]" valueReference="116" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="qd[7]" valueReference="117" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="link[1].p[1]" valueReference="201" description="position of link 1's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="link[1].p[2]" valueReference="202" description="position of link 1's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="link[1].p[3]" valueReference="203" description="position of link 1's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="link[1].quat[1]" valueReference="204" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="link[1].quat[2]" valueReference="205" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="link[1].quat[3]" valueReference="206" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="link[1].quat[4]" valueReference="207" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="link[1].w[1]" valueReference="208" description="angular velocity of link 1's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="link[1].w[2]" valueReference="209" description="angular velocity of link 1's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="link[1].w[3]" valueReference="210" description="angular velocity of link 1's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="link[1].v[1]" valueReference="211" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="link[1].v[2]" valueReference="212" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="link[1].v[3]" valueReference="213" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="link[2].p[1]" valueReference="221" description="position of link 2's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="link[2].p[2]" valueReference="222" description="position of link 2's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="link[2].p[3]" valueReference="223" description="position of link 2's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="link[2].quat[1]" valueReference="224" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="link[2].quat[2]" valueReference="225" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="link[2].quat[3]" valueReference="226" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="link[2].quat[4]" valueReference="227" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="link[2].w[1]" valueReference="228" description="angular velocity of link 2's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="link[2].w[2]" valueReference="229" description="angular velocity of link 2's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="link[2].w[3]" valueReference="230" description="angular velocity of link 2's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="link[2].v[1]" valueReference="231" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="link[2].v[2]" valueReference="232" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="link[2].v[3]" valueReference="233" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="link[3].p[1]" valueReference="241" description="position of link 3's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="link[3].p[2]" valueReference="242" description="position of link 3's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="link[3].p[3]" valueReference="243" description="position of link 3's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="link[3].quat[1]" valueReference="244" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="link[3].quat[2]" valueReference="245" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="link[3].quat[3]" valueReference="246" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="link[3].quat[4]" valueReference="247" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="link[3].w[1]" valueReference="248" description="angular velocity of link 3's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="link[3].w[2]" valueReference="249" description="angular velocity of link 3's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="link[3].w[3]" valueReference="250" description="angular velocity of link 3's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="link[3].v[1]" valueReference="251" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="link[3].v[2]" valueReference="252" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="link[3].v[3]" valueReference="253" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="link[4].p[1]" valueReference="261" description="position of link 4's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="link[4].p[2]" valueReference="262" description="position of link 4's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="link[4].p[3]" valueReference="263" description="position of link 4's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="link[4].quat[1]" valueReference="264" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="link[4].quat[2]" valueReference="265" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="link[4].quat[3]" valueReference="266" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="link[4].quat[4]" valueReference="267" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="link[4].w[1]" valueReference="268" description="angular velocity of link 4's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="link[4].w[2]" valueReference="269" description="angular velocity of link 4's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="link[4].w[3]" valueReference="270" description="angular velocity of link 4's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="link[4].v[1]" valueReference="271" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="link[4].v[2]" valueReference="272" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="link[4].v[3]" valueReference="273" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="link[5].p[1]" valueReference="281" description="position of link 5's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="link[5].p[2]" valueReference="282" description="position of link 5's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="link[5].p[3]" valueReference="283" description="position of link 5's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="link[5].quat[1]" valueReference="284" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="link[5].quat[2]" valueReference="285" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="link[5].quat[3]" valueReference="286" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="link[5].quat[4]" valueReference="287" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="link[5].w[1]" valueReference="288" description="angular velocity of link 5's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="link[5].w[2]" valueReference="289" description="angular velocity of link 5's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="link[5].w[3]" valueReference="290" description="angular velocity of link 5's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="link[5].v[1]" valueReference="291" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="link[5].v[2]" valueReference="292" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="link[5].v[3]" valueReference="293" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="link[6].p[1]" valueReference="301" description="position of link 6's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="link[6].p[2]" valueReference="302" description="position of link 6's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="link[6].p[3]" valueReference="303" description="position of link 6's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="link[6].quat[1]" valueReference="304" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="link[6].quat[2]" valueReference="305" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="link[6].quat[3]" valueReference="306" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="link[6].quat[4]" valueReference="307" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="link[6].w[1]" valueReference="308" description="angular velocity of link 6's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="link[6].w[2]" valueReference="309" description="angular velocity of link 6's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="link[6].w[3]" valueReference="310" description="angular velocity of link 6's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="link[6].v[1]" valueReference="311" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="link[6].v[2]" valueReference="312" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="link[6].v[3]" valueReference="313" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="link[7].p[1]" valueReference="321" description="position of link 7's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="link[7].p[2]" valueReference="322" description="position of link 7's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="link[7].p[3]" valueReference="323" description="position of link 7's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="link[7].quat[1]" valueReference="324" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="link[7].quat[2]" valueReference="325" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="link[7].quat[3]" valueReference="326" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="link[7].quat[4]" valueReference="327" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="link[7].w[1]" valueReference="328" description="angular velocity of link 7's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="link[7].w[2]" valueReference="329" description="angular velocity of link 7's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="link[7].w[3]" valueReference="330" description="angular velocity of link 7's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="link[7].v[1]" valueReference="331" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="link[7].v[2]" valueReference="332" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="link[7].v[3]" valueReference="333" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="flange.p[1]" valueReference="401" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="flange.p[2]" valueReference="402" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="flange.p[3]" valueReference="403" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="flange.quat[1]" valueReference="404" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="flange.quat[2]" valueReference="405" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="flange.quat[3]" valueReference="406" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="flange.quat[4]" valueReference="407" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="kinetic_energy" valueReference="501" description="kinetic energy of the links, 1/2 qd' M qd" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="potential_energy" valueReference="502" description="gravitational potential energy, zero at the world origin" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="wall_energy" valueReference="503" description="energy stored in the joint-limit walls' springs" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="total_energy" valueReference="504" description="kinetic + potential + wall energy" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="power_joint_torques" valueReference="511" description="power into the arm through the joint torque ports, tau . qd" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="power_collision_wrenches" valueReference="512" description="power into the arm through the collision wrench ports" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="power_friction" valueReference="513" description="power dissipated by joint friction (viscous, Coulomb, Stribeck), &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="power_limit_walls" valueReference="514" description="power dissipated by the joint-limit walls' dampers, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="rhs_evaluations" valueReference="601" description="forward-dynamics evaluations of the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="damping[1]" valueReference="1001" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="1.808064"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="damping[2]" valueReference="1002" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="damping[3]" valueReference="1003" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.13961"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="damping[4]" valueReference="1004" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="damping[5]" valueReference="1005" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="damping[6]" valueReference="1006" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.233465"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="damping[7]" valueReference="1007" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.138812"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="coulomb[1]" valueReference="1011" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.235428"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="coulomb[2]" valueReference="1012" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.31534"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="coulomb[3]" valueReference="1013" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.462779"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="coulomb[4]" valueReference="1014" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.457496"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="coulomb[5]" valueReference="1015" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.774149"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="coulomb[6]" valueReference="1016" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.178525"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="coulomb[7]" valueReference="1017" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.023796"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="coulomb_velocity_scale" valueReference="1020" description="rate below which Coulomb friction acts as a viscous damper (coulomb / scale)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="AngularVelocity" min="1e-06" start="0.05"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="stribeck[1]" valueReference="1071" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.589383"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="stribeck[2]" valueReference="1072" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.328409"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="stribeck[3]" valueReference="1073" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="stribeck[4]" valueReference="1074" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.233443"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="stribeck[5]" valueReference="1075" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="1.11899"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="stribeck[6]" valueReference="1076" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.023393"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="stribeck[7]" valueReference="1077" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="stribeck_velocity" valueReference="1080" description="rate over which the Stribeck break-away friction decays" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="AngularVelocity" min="1e-06" start="0.1"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="limit_stiffness" valueReference="1021" description="stiffness of the joint-limit walls" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="limit_damping" valueReference="1022" description="damping of the joint-limit walls, acting only while moving into a wall" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="300"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="limits_enabled" valueReference="1023" description="1: joint-limit walls at the URDF limits; 0: no limits" causality="parameter" variability="tunable" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="gravity[1]" valueReference="1031" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="gravity[2]" valueReference="1032" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="gravity[3]" valueReference="1033" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="payload_mass" valueReference="1041" description="point mass carried at the flange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="payload_com[1]" valueReference="1042" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="payload_com[2]" valueReference="1043" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="payload_com[3]" valueReference="1044" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="solver" valueReference="1051" description="integration method inside the FMU" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="7"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="relative_tolerance" valueReference="1052" description="relative tolerance of the adaptive solvers (fmi2SetupExperiment's tolerance overrides it)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="1" start="1e-06"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="absolute_tolerance" valueReference="1053" description="absolute tolerance of the adaptive solvers [rad, rad/s]" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-16" start="1e-07"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="fixed_step" valueReference="1054" description="step of the fixed-step solvers (rk4, euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-09" start="1e-04"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="max_steps" valueReference="1055" description="most internal solver steps in one communication step before a Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="100000"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="robot_description" valueReference="1061" description="URDF of the arm: relative to the FMU's resources folder (identified/lwr4plus_identified.urdf: identified on the real arm; kuka_lwr4plus.urdf: the reference, box-approximated inertias), or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <String start="identified/lwr4plus_identified.urdf"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies="43 44 45 46 47 48 49"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
