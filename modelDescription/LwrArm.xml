<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of LwrArm by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="LwrArm" guid="{5fa32837-d957-c3da-48e6-8ba0f83d22ce}" description="KUKA LWR 4+ seven-axis arm: exact minimal-coordinate rigid-body dynamics of the serial-link port-based model (links and joints exchanging twists and wrenches), with joint friction and joint-limit walls, integrated by SUNDIALS (CVODE, ARKODE) or fixed-step Runge-Kutta." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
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
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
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
    <ScalarVariable name="contact_law.stiffness" valueReference="1901" description="Hunt-Crossley stiffness k [N/m^n] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="contact_law.exponent" valueReference="1902" description="Hunt-Crossley exponent n of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="1" start="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="contact_law.damping" valueReference="1903" description="Hunt-Crossley damping c [s/m] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real unit="s/m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="contact_law.friction_coefficient" valueReference="1904" description="Coulomb friction coefficient mu of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="contact_law.friction_velocity" valueReference="1905" description="sliding speed of the friction regularisation [m/s] of the contact slots (the ContactWorld's contact_law outputs)" causality="input" variability="continuous">
      <Real declaredType="Velocity" min="1e-09" start="0.001"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="link[1].contact[1].depth" valueReference="2001" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 1 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="link[1].contact[1].point[1]" valueReference="2002" description="contact point of contact slot 1 of link 1, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="link[1].contact[1].point[2]" valueReference="2003" description="contact point of contact slot 1 of link 1, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="link[1].contact[1].point[3]" valueReference="2004" description="contact point of contact slot 1 of link 1, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="link[1].contact[1].normal[1]" valueReference="2005" description="unit normal of contact slot 1 of link 1 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="link[1].contact[1].normal[2]" valueReference="2006" description="unit normal of contact slot 1 of link 1 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="link[1].contact[1].normal[3]" valueReference="2007" description="unit normal of contact slot 1 of link 1 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="link[1].contact[1].other_velocity[1]" valueReference="2008" description="velocity of the other side's point of contact slot 1 of link 1, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="link[1].contact[1].other_velocity[2]" valueReference="2009" description="velocity of the other side's point of contact slot 1 of link 1, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="link[1].contact[1].other_velocity[3]" valueReference="2010" description="velocity of the other side's point of contact slot 1 of link 1, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="link[1].contact[2].depth" valueReference="2011" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 1 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="link[1].contact[2].point[1]" valueReference="2012" description="contact point of contact slot 2 of link 1, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="link[1].contact[2].point[2]" valueReference="2013" description="contact point of contact slot 2 of link 1, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="link[1].contact[2].point[3]" valueReference="2014" description="contact point of contact slot 2 of link 1, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="link[1].contact[2].normal[1]" valueReference="2015" description="unit normal of contact slot 2 of link 1 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="link[1].contact[2].normal[2]" valueReference="2016" description="unit normal of contact slot 2 of link 1 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="link[1].contact[2].normal[3]" valueReference="2017" description="unit normal of contact slot 2 of link 1 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="link[1].contact[2].other_velocity[1]" valueReference="2018" description="velocity of the other side's point of contact slot 2 of link 1, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="link[1].contact[2].other_velocity[2]" valueReference="2019" description="velocity of the other side's point of contact slot 2 of link 1, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="link[1].contact[2].other_velocity[3]" valueReference="2020" description="velocity of the other side's point of contact slot 2 of link 1, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="link[1].contact[3].depth" valueReference="2021" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 1 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="link[1].contact[3].point[1]" valueReference="2022" description="contact point of contact slot 3 of link 1, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="link[1].contact[3].point[2]" valueReference="2023" description="contact point of contact slot 3 of link 1, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="link[1].contact[3].point[3]" valueReference="2024" description="contact point of contact slot 3 of link 1, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="link[1].contact[3].normal[1]" valueReference="2025" description="unit normal of contact slot 3 of link 1 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="link[1].contact[3].normal[2]" valueReference="2026" description="unit normal of contact slot 3 of link 1 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="link[1].contact[3].normal[3]" valueReference="2027" description="unit normal of contact slot 3 of link 1 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="link[1].contact[3].other_velocity[1]" valueReference="2028" description="velocity of the other side's point of contact slot 3 of link 1, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="link[1].contact[3].other_velocity[2]" valueReference="2029" description="velocity of the other side's point of contact slot 3 of link 1, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="link[1].contact[3].other_velocity[3]" valueReference="2030" description="velocity of the other side's point of contact slot 3 of link 1, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="link[1].contact[4].depth" valueReference="2031" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 1 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="link[1].contact[4].point[1]" valueReference="2032" description="contact point of contact slot 4 of link 1, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="link[1].contact[4].point[2]" valueReference="2033" description="contact point of contact slot 4 of link 1, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="link[1].contact[4].point[3]" valueReference="2034" description="contact point of contact slot 4 of link 1, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="link[1].contact[4].normal[1]" valueReference="2035" description="unit normal of contact slot 4 of link 1 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="link[1].contact[4].normal[2]" valueReference="2036" description="unit normal of contact slot 4 of link 1 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="link[1].contact[4].normal[3]" valueReference="2037" description="unit normal of contact slot 4 of link 1 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="link[1].contact[4].other_velocity[1]" valueReference="2038" description="velocity of the other side's point of contact slot 4 of link 1, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="link[1].contact[4].other_velocity[2]" valueReference="2039" description="velocity of the other side's point of contact slot 4 of link 1, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="link[1].contact[4].other_velocity[3]" valueReference="2040" description="velocity of the other side's point of contact slot 4 of link 1, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="link[2].contact[1].depth" valueReference="2101" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 2 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="link[2].contact[1].point[1]" valueReference="2102" description="contact point of contact slot 1 of link 2, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="link[2].contact[1].point[2]" valueReference="2103" description="contact point of contact slot 1 of link 2, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="link[2].contact[1].point[3]" valueReference="2104" description="contact point of contact slot 1 of link 2, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="link[2].contact[1].normal[1]" valueReference="2105" description="unit normal of contact slot 1 of link 2 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="link[2].contact[1].normal[2]" valueReference="2106" description="unit normal of contact slot 1 of link 2 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="link[2].contact[1].normal[3]" valueReference="2107" description="unit normal of contact slot 1 of link 2 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="link[2].contact[1].other_velocity[1]" valueReference="2108" description="velocity of the other side's point of contact slot 1 of link 2, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="link[2].contact[1].other_velocity[2]" valueReference="2109" description="velocity of the other side's point of contact slot 1 of link 2, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="link[2].contact[1].other_velocity[3]" valueReference="2110" description="velocity of the other side's point of contact slot 1 of link 2, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="link[2].contact[2].depth" valueReference="2111" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 2 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="link[2].contact[2].point[1]" valueReference="2112" description="contact point of contact slot 2 of link 2, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="link[2].contact[2].point[2]" valueReference="2113" description="contact point of contact slot 2 of link 2, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="link[2].contact[2].point[3]" valueReference="2114" description="contact point of contact slot 2 of link 2, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="link[2].contact[2].normal[1]" valueReference="2115" description="unit normal of contact slot 2 of link 2 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="link[2].contact[2].normal[2]" valueReference="2116" description="unit normal of contact slot 2 of link 2 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="link[2].contact[2].normal[3]" valueReference="2117" description="unit normal of contact slot 2 of link 2 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="link[2].contact[2].other_velocity[1]" valueReference="2118" description="velocity of the other side's point of contact slot 2 of link 2, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="link[2].contact[2].other_velocity[2]" valueReference="2119" description="velocity of the other side's point of contact slot 2 of link 2, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="link[2].contact[2].other_velocity[3]" valueReference="2120" description="velocity of the other side's point of contact slot 2 of link 2, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="link[2].contact[3].depth" valueReference="2121" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 2 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="link[2].contact[3].point[1]" valueReference="2122" description="contact point of contact slot 3 of link 2, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="link[2].contact[3].point[2]" valueReference="2123" description="contact point of contact slot 3 of link 2, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="link[2].contact[3].point[3]" valueReference="2124" description="contact point of contact slot 3 of link 2, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="link[2].contact[3].normal[1]" valueReference="2125" description="unit normal of contact slot 3 of link 2 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="link[2].contact[3].normal[2]" valueReference="2126" description="unit normal of contact slot 3 of link 2 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="link[2].contact[3].normal[3]" valueReference="2127" description="unit normal of contact slot 3 of link 2 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="link[2].contact[3].other_velocity[1]" valueReference="2128" description="velocity of the other side's point of contact slot 3 of link 2, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="link[2].contact[3].other_velocity[2]" valueReference="2129" description="velocity of the other side's point of contact slot 3 of link 2, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="link[2].contact[3].other_velocity[3]" valueReference="2130" description="velocity of the other side's point of contact slot 3 of link 2, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="link[2].contact[4].depth" valueReference="2131" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 2 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="link[2].contact[4].point[1]" valueReference="2132" description="contact point of contact slot 4 of link 2, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="link[2].contact[4].point[2]" valueReference="2133" description="contact point of contact slot 4 of link 2, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="link[2].contact[4].point[3]" valueReference="2134" description="contact point of contact slot 4 of link 2, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="link[2].contact[4].normal[1]" valueReference="2135" description="unit normal of contact slot 4 of link 2 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="link[2].contact[4].normal[2]" valueReference="2136" description="unit normal of contact slot 4 of link 2 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="link[2].contact[4].normal[3]" valueReference="2137" description="unit normal of contact slot 4 of link 2 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="link[2].contact[4].other_velocity[1]" valueReference="2138" description="velocity of the other side's point of contact slot 4 of link 2, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="link[2].contact[4].other_velocity[2]" valueReference="2139" description="velocity of the other side's point of contact slot 4 of link 2, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="link[2].contact[4].other_velocity[3]" valueReference="2140" description="velocity of the other side's point of contact slot 4 of link 2, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="link[3].contact[1].depth" valueReference="2201" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 3 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="link[3].contact[1].point[1]" valueReference="2202" description="contact point of contact slot 1 of link 3, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="link[3].contact[1].point[2]" valueReference="2203" description="contact point of contact slot 1 of link 3, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="link[3].contact[1].point[3]" valueReference="2204" description="contact point of contact slot 1 of link 3, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="link[3].contact[1].normal[1]" valueReference="2205" description="unit normal of contact slot 1 of link 3 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="link[3].contact[1].normal[2]" valueReference="2206" description="unit normal of contact slot 1 of link 3 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="link[3].contact[1].normal[3]" valueReference="2207" description="unit normal of contact slot 1 of link 3 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="link[3].contact[1].other_velocity[1]" valueReference="2208" description="velocity of the other side's point of contact slot 1 of link 3, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="link[3].contact[1].other_velocity[2]" valueReference="2209" description="velocity of the other side's point of contact slot 1 of link 3, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="link[3].contact[1].other_velocity[3]" valueReference="2210" description="velocity of the other side's point of contact slot 1 of link 3, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="link[3].contact[2].depth" valueReference="2211" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 3 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="link[3].contact[2].point[1]" valueReference="2212" description="contact point of contact slot 2 of link 3, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="link[3].contact[2].point[2]" valueReference="2213" description="contact point of contact slot 2 of link 3, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="link[3].contact[2].point[3]" valueReference="2214" description="contact point of contact slot 2 of link 3, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="link[3].contact[2].normal[1]" valueReference="2215" description="unit normal of contact slot 2 of link 3 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="link[3].contact[2].normal[2]" valueReference="2216" description="unit normal of contact slot 2 of link 3 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="link[3].contact[2].normal[3]" valueReference="2217" description="unit normal of contact slot 2 of link 3 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="link[3].contact[2].other_velocity[1]" valueReference="2218" description="velocity of the other side's point of contact slot 2 of link 3, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="link[3].contact[2].other_velocity[2]" valueReference="2219" description="velocity of the other side's point of contact slot 2 of link 3, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="link[3].contact[2].other_velocity[3]" valueReference="2220" description="velocity of the other side's point of contact slot 2 of link 3, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="link[3].contact[3].depth" valueReference="2221" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 3 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="link[3].contact[3].point[1]" valueReference="2222" description="contact point of contact slot 3 of link 3, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="link[3].contact[3].point[2]" valueReference="2223" description="contact point of contact slot 3 of link 3, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="link[3].contact[3].point[3]" valueReference="2224" description="contact point of contact slot 3 of link 3, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="link[3].contact[3].normal[1]" valueReference="2225" description="unit normal of contact slot 3 of link 3 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="link[3].contact[3].normal[2]" valueReference="2226" description="unit normal of contact slot 3 of link 3 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="link[3].contact[3].normal[3]" valueReference="2227" description="unit normal of contact slot 3 of link 3 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="link[3].contact[3].other_velocity[1]" valueReference="2228" description="velocity of the other side's point of contact slot 3 of link 3, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="link[3].contact[3].other_velocity[2]" valueReference="2229" description="velocity of the other side's point of contact slot 3 of link 3, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="link[3].contact[3].other_velocity[3]" valueReference="2230" description="velocity of the other side's point of contact slot 3 of link 3, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="link[3].contact[4].depth" valueReference="2231" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 3 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="link[3].contact[4].point[1]" valueReference="2232" description="contact point of contact slot 4 of link 3, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="link[3].contact[4].point[2]" valueReference="2233" description="contact point of contact slot 4 of link 3, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="link[3].contact[4].point[3]" valueReference="2234" description="contact point of contact slot 4 of link 3, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="link[3].contact[4].normal[1]" valueReference="2235" description="unit normal of contact slot 4 of link 3 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="link[3].contact[4].normal[2]" valueReference="2236" description="unit normal of contact slot 4 of link 3 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="link[3].contact[4].normal[3]" valueReference="2237" description="unit normal of contact slot 4 of link 3 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="link[3].contact[4].other_velocity[1]" valueReference="2238" description="velocity of the other side's point of contact slot 4 of link 3, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="link[3].contact[4].other_velocity[2]" valueReference="2239" description="velocity of the other side's point of contact slot 4 of link 3, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="link[3].contact[4].other_velocity[3]" valueReference="2240" description="velocity of the other side's point of contact slot 4 of link 3, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="link[4].contact[1].depth" valueReference="2301" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 4 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="link[4].contact[1].point[1]" valueReference="2302" description="contact point of contact slot 1 of link 4, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="link[4].contact[1].point[2]" valueReference="2303" description="contact point of contact slot 1 of link 4, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="link[4].contact[1].point[3]" valueReference="2304" description="contact point of contact slot 1 of link 4, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="link[4].contact[1].normal[1]" valueReference="2305" description="unit normal of contact slot 1 of link 4 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="link[4].contact[1].normal[2]" valueReference="2306" description="unit normal of contact slot 1 of link 4 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="link[4].contact[1].normal[3]" valueReference="2307" description="unit normal of contact slot 1 of link 4 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="link[4].contact[1].other_velocity[1]" valueReference="2308" description="velocity of the other side's point of contact slot 1 of link 4, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="link[4].contact[1].other_velocity[2]" valueReference="2309" description="velocity of the other side's point of contact slot 1 of link 4, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="link[4].contact[1].other_velocity[3]" valueReference="2310" description="velocity of the other side's point of contact slot 1 of link 4, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="link[4].contact[2].depth" valueReference="2311" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 4 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="link[4].contact[2].point[1]" valueReference="2312" description="contact point of contact slot 2 of link 4, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="link[4].contact[2].point[2]" valueReference="2313" description="contact point of contact slot 2 of link 4, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="link[4].contact[2].point[3]" valueReference="2314" description="contact point of contact slot 2 of link 4, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="link[4].contact[2].normal[1]" valueReference="2315" description="unit normal of contact slot 2 of link 4 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="link[4].contact[2].normal[2]" valueReference="2316" description="unit normal of contact slot 2 of link 4 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="link[4].contact[2].normal[3]" valueReference="2317" description="unit normal of contact slot 2 of link 4 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="link[4].contact[2].other_velocity[1]" valueReference="2318" description="velocity of the other side's point of contact slot 2 of link 4, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="link[4].contact[2].other_velocity[2]" valueReference="2319" description="velocity of the other side's point of contact slot 2 of link 4, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="link[4].contact[2].other_velocity[3]" valueReference="2320" description="velocity of the other side's point of contact slot 2 of link 4, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="link[4].contact[3].depth" valueReference="2321" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 4 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="link[4].contact[3].point[1]" valueReference="2322" description="contact point of contact slot 3 of link 4, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="link[4].contact[3].point[2]" valueReference="2323" description="contact point of contact slot 3 of link 4, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="link[4].contact[3].point[3]" valueReference="2324" description="contact point of contact slot 3 of link 4, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="link[4].contact[3].normal[1]" valueReference="2325" description="unit normal of contact slot 3 of link 4 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="link[4].contact[3].normal[2]" valueReference="2326" description="unit normal of contact slot 3 of link 4 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="link[4].contact[3].normal[3]" valueReference="2327" description="unit normal of contact slot 3 of link 4 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="link[4].contact[3].other_velocity[1]" valueReference="2328" description="velocity of the other side's point of contact slot 3 of link 4, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="link[4].contact[3].other_velocity[2]" valueReference="2329" description="velocity of the other side's point of contact slot 3 of link 4, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="link[4].contact[3].other_velocity[3]" valueReference="2330" description="velocity of the other side's point of contact slot 3 of link 4, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="link[4].contact[4].depth" valueReference="2331" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 4 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="link[4].contact[4].point[1]" valueReference="2332" description="contact point of contact slot 4 of link 4, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="link[4].contact[4].point[2]" valueReference="2333" description="contact point of contact slot 4 of link 4, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="link[4].contact[4].point[3]" valueReference="2334" description="contact point of contact slot 4 of link 4, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="link[4].contact[4].normal[1]" valueReference="2335" description="unit normal of contact slot 4 of link 4 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="link[4].contact[4].normal[2]" valueReference="2336" description="unit normal of contact slot 4 of link 4 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="link[4].contact[4].normal[3]" valueReference="2337" description="unit normal of contact slot 4 of link 4 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="link[4].contact[4].other_velocity[1]" valueReference="2338" description="velocity of the other side's point of contact slot 4 of link 4, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="link[4].contact[4].other_velocity[2]" valueReference="2339" description="velocity of the other side's point of contact slot 4 of link 4, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="link[4].contact[4].other_velocity[3]" valueReference="2340" description="velocity of the other side's point of contact slot 4 of link 4, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="link[5].contact[1].depth" valueReference="2401" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 5 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="link[5].contact[1].point[1]" valueReference="2402" description="contact point of contact slot 1 of link 5, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="link[5].contact[1].point[2]" valueReference="2403" description="contact point of contact slot 1 of link 5, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="link[5].contact[1].point[3]" valueReference="2404" description="contact point of contact slot 1 of link 5, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="link[5].contact[1].normal[1]" valueReference="2405" description="unit normal of contact slot 1 of link 5 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="link[5].contact[1].normal[2]" valueReference="2406" description="unit normal of contact slot 1 of link 5 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="link[5].contact[1].normal[3]" valueReference="2407" description="unit normal of contact slot 1 of link 5 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="link[5].contact[1].other_velocity[1]" valueReference="2408" description="velocity of the other side's point of contact slot 1 of link 5, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="link[5].contact[1].other_velocity[2]" valueReference="2409" description="velocity of the other side's point of contact slot 1 of link 5, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="link[5].contact[1].other_velocity[3]" valueReference="2410" description="velocity of the other side's point of contact slot 1 of link 5, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="link[5].contact[2].depth" valueReference="2411" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 5 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="link[5].contact[2].point[1]" valueReference="2412" description="contact point of contact slot 2 of link 5, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="link[5].contact[2].point[2]" valueReference="2413" description="contact point of contact slot 2 of link 5, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="link[5].contact[2].point[3]" valueReference="2414" description="contact point of contact slot 2 of link 5, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="link[5].contact[2].normal[1]" valueReference="2415" description="unit normal of contact slot 2 of link 5 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="link[5].contact[2].normal[2]" valueReference="2416" description="unit normal of contact slot 2 of link 5 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="link[5].contact[2].normal[3]" valueReference="2417" description="unit normal of contact slot 2 of link 5 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="link[5].contact[2].other_velocity[1]" valueReference="2418" description="velocity of the other side's point of contact slot 2 of link 5, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="link[5].contact[2].other_velocity[2]" valueReference="2419" description="velocity of the other side's point of contact slot 2 of link 5, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="link[5].contact[2].other_velocity[3]" valueReference="2420" description="velocity of the other side's point of contact slot 2 of link 5, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="link[5].contact[3].depth" valueReference="2421" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 5 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="link[5].contact[3].point[1]" valueReference="2422" description="contact point of contact slot 3 of link 5, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="link[5].contact[3].point[2]" valueReference="2423" description="contact point of contact slot 3 of link 5, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="link[5].contact[3].point[3]" valueReference="2424" description="contact point of contact slot 3 of link 5, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="link[5].contact[3].normal[1]" valueReference="2425" description="unit normal of contact slot 3 of link 5 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="link[5].contact[3].normal[2]" valueReference="2426" description="unit normal of contact slot 3 of link 5 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="link[5].contact[3].normal[3]" valueReference="2427" description="unit normal of contact slot 3 of link 5 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="link[5].contact[3].other_velocity[1]" valueReference="2428" description="velocity of the other side's point of contact slot 3 of link 5, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="link[5].contact[3].other_velocity[2]" valueReference="2429" description="velocity of the other side's point of contact slot 3 of link 5, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="link[5].contact[3].other_velocity[3]" valueReference="2430" description="velocity of the other side's point of contact slot 3 of link 5, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="link[5].contact[4].depth" valueReference="2431" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 5 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="link[5].contact[4].point[1]" valueReference="2432" description="contact point of contact slot 4 of link 5, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="link[5].contact[4].point[2]" valueReference="2433" description="contact point of contact slot 4 of link 5, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="link[5].contact[4].point[3]" valueReference="2434" description="contact point of contact slot 4 of link 5, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="link[5].contact[4].normal[1]" valueReference="2435" description="unit normal of contact slot 4 of link 5 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="link[5].contact[4].normal[2]" valueReference="2436" description="unit normal of contact slot 4 of link 5 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="link[5].contact[4].normal[3]" valueReference="2437" description="unit normal of contact slot 4 of link 5 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="link[5].contact[4].other_velocity[1]" valueReference="2438" description="velocity of the other side's point of contact slot 4 of link 5, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="link[5].contact[4].other_velocity[2]" valueReference="2439" description="velocity of the other side's point of contact slot 4 of link 5, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="link[5].contact[4].other_velocity[3]" valueReference="2440" description="velocity of the other side's point of contact slot 4 of link 5, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="link[6].contact[1].depth" valueReference="2501" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 6 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="link[6].contact[1].point[1]" valueReference="2502" description="contact point of contact slot 1 of link 6, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="link[6].contact[1].point[2]" valueReference="2503" description="contact point of contact slot 1 of link 6, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="link[6].contact[1].point[3]" valueReference="2504" description="contact point of contact slot 1 of link 6, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="link[6].contact[1].normal[1]" valueReference="2505" description="unit normal of contact slot 1 of link 6 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="link[6].contact[1].normal[2]" valueReference="2506" description="unit normal of contact slot 1 of link 6 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="link[6].contact[1].normal[3]" valueReference="2507" description="unit normal of contact slot 1 of link 6 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="link[6].contact[1].other_velocity[1]" valueReference="2508" description="velocity of the other side's point of contact slot 1 of link 6, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="link[6].contact[1].other_velocity[2]" valueReference="2509" description="velocity of the other side's point of contact slot 1 of link 6, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="link[6].contact[1].other_velocity[3]" valueReference="2510" description="velocity of the other side's point of contact slot 1 of link 6, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="link[6].contact[2].depth" valueReference="2511" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 6 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="link[6].contact[2].point[1]" valueReference="2512" description="contact point of contact slot 2 of link 6, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="link[6].contact[2].point[2]" valueReference="2513" description="contact point of contact slot 2 of link 6, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="link[6].contact[2].point[3]" valueReference="2514" description="contact point of contact slot 2 of link 6, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="link[6].contact[2].normal[1]" valueReference="2515" description="unit normal of contact slot 2 of link 6 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="link[6].contact[2].normal[2]" valueReference="2516" description="unit normal of contact slot 2 of link 6 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="link[6].contact[2].normal[3]" valueReference="2517" description="unit normal of contact slot 2 of link 6 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="link[6].contact[2].other_velocity[1]" valueReference="2518" description="velocity of the other side's point of contact slot 2 of link 6, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="link[6].contact[2].other_velocity[2]" valueReference="2519" description="velocity of the other side's point of contact slot 2 of link 6, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="link[6].contact[2].other_velocity[3]" valueReference="2520" description="velocity of the other side's point of contact slot 2 of link 6, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="link[6].contact[3].depth" valueReference="2521" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 6 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="link[6].contact[3].point[1]" valueReference="2522" description="contact point of contact slot 3 of link 6, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="link[6].contact[3].point[2]" valueReference="2523" description="contact point of contact slot 3 of link 6, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="link[6].contact[3].point[3]" valueReference="2524" description="contact point of contact slot 3 of link 6, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="link[6].contact[3].normal[1]" valueReference="2525" description="unit normal of contact slot 3 of link 6 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="link[6].contact[3].normal[2]" valueReference="2526" description="unit normal of contact slot 3 of link 6 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="link[6].contact[3].normal[3]" valueReference="2527" description="unit normal of contact slot 3 of link 6 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="link[6].contact[3].other_velocity[1]" valueReference="2528" description="velocity of the other side's point of contact slot 3 of link 6, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="link[6].contact[3].other_velocity[2]" valueReference="2529" description="velocity of the other side's point of contact slot 3 of link 6, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="link[6].contact[3].other_velocity[3]" valueReference="2530" description="velocity of the other side's point of contact slot 3 of link 6, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="link[6].contact[4].depth" valueReference="2531" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 6 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="link[6].contact[4].point[1]" valueReference="2532" description="contact point of contact slot 4 of link 6, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="link[6].contact[4].point[2]" valueReference="2533" description="contact point of contact slot 4 of link 6, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="link[6].contact[4].point[3]" valueReference="2534" description="contact point of contact slot 4 of link 6, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="link[6].contact[4].normal[1]" valueReference="2535" description="unit normal of contact slot 4 of link 6 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="link[6].contact[4].normal[2]" valueReference="2536" description="unit normal of contact slot 4 of link 6 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="link[6].contact[4].normal[3]" valueReference="2537" description="unit normal of contact slot 4 of link 6 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="link[6].contact[4].other_velocity[1]" valueReference="2538" description="velocity of the other side's point of contact slot 4 of link 6, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="link[6].contact[4].other_velocity[2]" valueReference="2539" description="velocity of the other side's point of contact slot 4 of link 6, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="link[6].contact[4].other_velocity[3]" valueReference="2540" description="velocity of the other side's point of contact slot 4 of link 6, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="link[7].contact[1].depth" valueReference="2601" description="overlap (&gt; 0) or minus the gap of contact slot 1 of link 7 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="link[7].contact[1].point[1]" valueReference="2602" description="contact point of contact slot 1 of link 7, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="link[7].contact[1].point[2]" valueReference="2603" description="contact point of contact slot 1 of link 7, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="link[7].contact[1].point[3]" valueReference="2604" description="contact point of contact slot 1 of link 7, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="link[7].contact[1].normal[1]" valueReference="2605" description="unit normal of contact slot 1 of link 7 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="link[7].contact[1].normal[2]" valueReference="2606" description="unit normal of contact slot 1 of link 7 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="link[7].contact[1].normal[3]" valueReference="2607" description="unit normal of contact slot 1 of link 7 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="link[7].contact[1].other_velocity[1]" valueReference="2608" description="velocity of the other side's point of contact slot 1 of link 7, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="link[7].contact[1].other_velocity[2]" valueReference="2609" description="velocity of the other side's point of contact slot 1 of link 7, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="link[7].contact[1].other_velocity[3]" valueReference="2610" description="velocity of the other side's point of contact slot 1 of link 7, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="link[7].contact[2].depth" valueReference="2611" description="overlap (&gt; 0) or minus the gap of contact slot 2 of link 7 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="link[7].contact[2].point[1]" valueReference="2612" description="contact point of contact slot 2 of link 7, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="link[7].contact[2].point[2]" valueReference="2613" description="contact point of contact slot 2 of link 7, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="link[7].contact[2].point[3]" valueReference="2614" description="contact point of contact slot 2 of link 7, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="link[7].contact[2].normal[1]" valueReference="2615" description="unit normal of contact slot 2 of link 7 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="link[7].contact[2].normal[2]" valueReference="2616" description="unit normal of contact slot 2 of link 7 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="link[7].contact[2].normal[3]" valueReference="2617" description="unit normal of contact slot 2 of link 7 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="link[7].contact[2].other_velocity[1]" valueReference="2618" description="velocity of the other side's point of contact slot 2 of link 7, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="link[7].contact[2].other_velocity[2]" valueReference="2619" description="velocity of the other side's point of contact slot 2 of link 7, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="link[7].contact[2].other_velocity[3]" valueReference="2620" description="velocity of the other side's point of contact slot 2 of link 7, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="link[7].contact[3].depth" valueReference="2621" description="overlap (&gt; 0) or minus the gap of contact slot 3 of link 7 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="link[7].contact[3].point[1]" valueReference="2622" description="contact point of contact slot 3 of link 7, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="link[7].contact[3].point[2]" valueReference="2623" description="contact point of contact slot 3 of link 7, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="link[7].contact[3].point[3]" valueReference="2624" description="contact point of contact slot 3 of link 7, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="link[7].contact[3].normal[1]" valueReference="2625" description="unit normal of contact slot 3 of link 7 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="link[7].contact[3].normal[2]" valueReference="2626" description="unit normal of contact slot 3 of link 7 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="link[7].contact[3].normal[3]" valueReference="2627" description="unit normal of contact slot 3 of link 7 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="link[7].contact[3].other_velocity[1]" valueReference="2628" description="velocity of the other side's point of contact slot 3 of link 7, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="link[7].contact[3].other_velocity[2]" valueReference="2629" description="velocity of the other side's point of contact slot 3 of link 7, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="link[7].contact[3].other_velocity[3]" valueReference="2630" description="velocity of the other side's point of contact slot 3 of link 7, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="link[7].contact[4].depth" valueReference="2631" description="overlap (&gt; 0) or minus the gap of contact slot 4 of link 7 at the communication point" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="link[7].contact[4].point[1]" valueReference="2632" description="contact point of contact slot 4 of link 7, fixed to the link, in its CoM frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="link[7].contact[4].point[2]" valueReference="2633" description="contact point of contact slot 4 of link 7, fixed to the link, in its CoM frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="link[7].contact[4].point[3]" valueReference="2634" description="contact point of contact slot 4 of link 7, fixed to the link, in its CoM frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="link[7].contact[4].normal[1]" valueReference="2635" description="unit normal of contact slot 4 of link 7 towards the link, in the world (zero: slot empty), axis 1" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="link[7].contact[4].normal[2]" valueReference="2636" description="unit normal of contact slot 4 of link 7 towards the link, in the world (zero: slot empty), axis 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="link[7].contact[4].normal[3]" valueReference="2637" description="unit normal of contact slot 4 of link 7 towards the link, in the world (zero: slot empty), axis 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="link[7].contact[4].other_velocity[1]" valueReference="2638" description="velocity of the other side's point of contact slot 4 of link 7, in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="link[7].contact[4].other_velocity[2]" valueReference="2639" description="velocity of the other side's point of contact slot 4 of link 7, in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="link[7].contact[4].other_velocity[3]" valueReference="2640" description="velocity of the other side's point of contact slot 4 of link 7, in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="q[1]" valueReference="101" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="q[2]" valueReference="102" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="q[3]" valueReference="103" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="q[4]" valueReference="104" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="q[5]" valueReference="105" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="q[6]" valueReference="106" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="q[7]" valueReference="107" description="joint angle; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="Angle" start="0"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="qd[1]" valueReference="111" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="qd[2]" valueReference="112" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="qd[3]" valueReference="113" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="qd[4]" valueReference="114" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="qd[5]" valueReference="115" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="qd[6]" valueReference="116" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="qd[7]" valueReference="117" description="joint rate; its start value is the initial state" causality="output" variability="continuous" initial="exact">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="link[1].p[1]" valueReference="201" description="position of link 1's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="link[1].p[2]" valueReference="202" description="position of link 1's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="link[1].p[3]" valueReference="203" description="position of link 1's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="link[1].quat[1]" valueReference="204" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="link[1].quat[2]" valueReference="205" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="link[1].quat[3]" valueReference="206" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="link[1].quat[4]" valueReference="207" description="orientation of link 1's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="link[1].w[1]" valueReference="208" description="angular velocity of link 1's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="link[1].w[2]" valueReference="209" description="angular velocity of link 1's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="link[1].w[3]" valueReference="210" description="angular velocity of link 1's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="link[1].v[1]" valueReference="211" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="link[1].v[2]" valueReference="212" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="link[1].v[3]" valueReference="213" description="velocity of link 1's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="link[2].p[1]" valueReference="221" description="position of link 2's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="link[2].p[2]" valueReference="222" description="position of link 2's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="link[2].p[3]" valueReference="223" description="position of link 2's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="link[2].quat[1]" valueReference="224" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="link[2].quat[2]" valueReference="225" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="link[2].quat[3]" valueReference="226" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="link[2].quat[4]" valueReference="227" description="orientation of link 2's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="link[2].w[1]" valueReference="228" description="angular velocity of link 2's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="link[2].w[2]" valueReference="229" description="angular velocity of link 2's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="link[2].w[3]" valueReference="230" description="angular velocity of link 2's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="link[2].v[1]" valueReference="231" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="link[2].v[2]" valueReference="232" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="link[2].v[3]" valueReference="233" description="velocity of link 2's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="link[3].p[1]" valueReference="241" description="position of link 3's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="link[3].p[2]" valueReference="242" description="position of link 3's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="link[3].p[3]" valueReference="243" description="position of link 3's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="link[3].quat[1]" valueReference="244" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="link[3].quat[2]" valueReference="245" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="link[3].quat[3]" valueReference="246" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="link[3].quat[4]" valueReference="247" description="orientation of link 3's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="link[3].w[1]" valueReference="248" description="angular velocity of link 3's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="link[3].w[2]" valueReference="249" description="angular velocity of link 3's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="link[3].w[3]" valueReference="250" description="angular velocity of link 3's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="link[3].v[1]" valueReference="251" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="link[3].v[2]" valueReference="252" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="link[3].v[3]" valueReference="253" description="velocity of link 3's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="link[4].p[1]" valueReference="261" description="position of link 4's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="link[4].p[2]" valueReference="262" description="position of link 4's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="link[4].p[3]" valueReference="263" description="position of link 4's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="link[4].quat[1]" valueReference="264" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="link[4].quat[2]" valueReference="265" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="link[4].quat[3]" valueReference="266" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="link[4].quat[4]" valueReference="267" description="orientation of link 4's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="link[4].w[1]" valueReference="268" description="angular velocity of link 4's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="link[4].w[2]" valueReference="269" description="angular velocity of link 4's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="link[4].w[3]" valueReference="270" description="angular velocity of link 4's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="link[4].v[1]" valueReference="271" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="link[4].v[2]" valueReference="272" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="link[4].v[3]" valueReference="273" description="velocity of link 4's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="link[5].p[1]" valueReference="281" description="position of link 5's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="link[5].p[2]" valueReference="282" description="position of link 5's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="link[5].p[3]" valueReference="283" description="position of link 5's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="link[5].quat[1]" valueReference="284" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="link[5].quat[2]" valueReference="285" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="link[5].quat[3]" valueReference="286" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="link[5].quat[4]" valueReference="287" description="orientation of link 5's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="link[5].w[1]" valueReference="288" description="angular velocity of link 5's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="link[5].w[2]" valueReference="289" description="angular velocity of link 5's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="link[5].w[3]" valueReference="290" description="angular velocity of link 5's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="link[5].v[1]" valueReference="291" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="link[5].v[2]" valueReference="292" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="link[5].v[3]" valueReference="293" description="velocity of link 5's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="link[6].p[1]" valueReference="301" description="position of link 6's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="link[6].p[2]" valueReference="302" description="position of link 6's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="link[6].p[3]" valueReference="303" description="position of link 6's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="link[6].quat[1]" valueReference="304" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="link[6].quat[2]" valueReference="305" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="link[6].quat[3]" valueReference="306" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="link[6].quat[4]" valueReference="307" description="orientation of link 6's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="link[6].w[1]" valueReference="308" description="angular velocity of link 6's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="link[6].w[2]" valueReference="309" description="angular velocity of link 6's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="link[6].w[3]" valueReference="310" description="angular velocity of link 6's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="link[6].v[1]" valueReference="311" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="link[6].v[2]" valueReference="312" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="link[6].v[3]" valueReference="313" description="velocity of link 6's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="link[7].p[1]" valueReference="321" description="position of link 7's CoM frame in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="link[7].p[2]" valueReference="322" description="position of link 7's CoM frame in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="link[7].p[3]" valueReference="323" description="position of link 7's CoM frame in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="link[7].quat[1]" valueReference="324" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="link[7].quat[2]" valueReference="325" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="link[7].quat[3]" valueReference="326" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="link[7].quat[4]" valueReference="327" description="orientation of link 7's CoM frame in the world, quaternion (w, x, y, z), w &gt;= 0, element 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="link[7].w[1]" valueReference="328" description="angular velocity of link 7's CoM frame, in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="link[7].w[2]" valueReference="329" description="angular velocity of link 7's CoM frame, in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="link[7].w[3]" valueReference="330" description="angular velocity of link 7's CoM frame, in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="AngularVelocity"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="link[7].v[1]" valueReference="331" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="link[7].v[2]" valueReference="332" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="link[7].v[3]" valueReference="333" description="velocity of link 7's CoM frame origin (the CoM), in that frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="flange.p[1]" valueReference="401" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="flange.p[2]" valueReference="402" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="flange.p[3]" valueReference="403" description="flange position in the world (frame of the last moving link)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="flange.quat[1]" valueReference="404" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="flange.quat[2]" valueReference="405" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="flange.quat[3]" valueReference="406" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="flange.quat[4]" valueReference="407" description="flange orientation in the world, quaternion (w, x, y, z), w &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="kinetic_energy" valueReference="501" description="kinetic energy of the links, 1/2 qd' M qd" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="potential_energy" valueReference="502" description="gravitational potential energy, zero at the world origin" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="wall_energy" valueReference="503" description="energy stored in the joint-limit walls' springs" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="total_energy" valueReference="504" description="kinetic + potential + wall energy" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="power_joint_torques" valueReference="511" description="power into the arm through the joint torque ports, tau . qd" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="power_collision_wrenches" valueReference="512" description="power into the arm through the collision wrench ports" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="power_friction" valueReference="513" description="power dissipated by joint friction (viscous, Coulomb, Stribeck), &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="power_limit_walls" valueReference="514" description="power dissipated by the joint-limit walls' dampers, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="rhs_evaluations" valueReference="601" description="forward-dynamics evaluations of the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="link[1].port_t[1]" valueReference="701" description="moment acting on link 1 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="link[1].port_t[2]" valueReference="702" description="moment acting on link 1 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="link[1].port_t[3]" valueReference="703" description="moment acting on link 1 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="link[1].port_f[1]" valueReference="704" description="force acting on link 1 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="link[1].port_f[2]" valueReference="705" description="force acting on link 1 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="link[1].port_f[3]" valueReference="706" description="force acting on link 1 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="link[2].port_t[1]" valueReference="707" description="moment acting on link 2 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="link[2].port_t[2]" valueReference="708" description="moment acting on link 2 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="link[2].port_t[3]" valueReference="709" description="moment acting on link 2 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="link[2].port_f[1]" valueReference="710" description="force acting on link 2 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="link[2].port_f[2]" valueReference="711" description="force acting on link 2 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="link[2].port_f[3]" valueReference="712" description="force acting on link 2 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="link[3].port_t[1]" valueReference="713" description="moment acting on link 3 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="link[3].port_t[2]" valueReference="714" description="moment acting on link 3 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="link[3].port_t[3]" valueReference="715" description="moment acting on link 3 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="link[3].port_f[1]" valueReference="716" description="force acting on link 3 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="link[3].port_f[2]" valueReference="717" description="force acting on link 3 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="link[3].port_f[3]" valueReference="718" description="force acting on link 3 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="link[4].port_t[1]" valueReference="719" description="moment acting on link 4 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="link[4].port_t[2]" valueReference="720" description="moment acting on link 4 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="link[4].port_t[3]" valueReference="721" description="moment acting on link 4 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="link[4].port_f[1]" valueReference="722" description="force acting on link 4 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="link[4].port_f[2]" valueReference="723" description="force acting on link 4 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="link[4].port_f[3]" valueReference="724" description="force acting on link 4 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="link[5].port_t[1]" valueReference="725" description="moment acting on link 5 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="link[5].port_t[2]" valueReference="726" description="moment acting on link 5 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="link[5].port_t[3]" valueReference="727" description="moment acting on link 5 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="link[5].port_f[1]" valueReference="728" description="force acting on link 5 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="link[5].port_f[2]" valueReference="729" description="force acting on link 5 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="link[5].port_f[3]" valueReference="730" description="force acting on link 5 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="link[6].port_t[1]" valueReference="731" description="moment acting on link 6 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="link[6].port_t[2]" valueReference="732" description="moment acting on link 6 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="link[6].port_t[3]" valueReference="733" description="moment acting on link 6 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="link[6].port_f[1]" valueReference="734" description="force acting on link 6 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="link[6].port_f[2]" valueReference="735" description="force acting on link 6 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="link[6].port_f[3]" valueReference="736" description="force acting on link 6 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="link[7].port_t[1]" valueReference="737" description="moment acting on link 7 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="link[7].port_t[2]" valueReference="738" description="moment acting on link 7 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="link[7].port_t[3]" valueReference="739" description="moment acting on link 7 about its CoM at the end of the step (the held input, with contact slots integrated along the step), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="link[7].port_f[1]" valueReference="740" description="force acting on link 7 at its CoM at the end of the step, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="link[7].port_f[2]" valueReference="741" description="force acting on link 7 at its CoM at the end of the step, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="link[7].port_f[3]" valueReference="742" description="force acting on link 7 at its CoM at the end of the step, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="damping[1]" valueReference="1001" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.531115"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="damping[2]" valueReference="1002" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="damping[3]" valueReference="1003" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.141085"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="damping[4]" valueReference="1004" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="damping[5]" valueReference="1005" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="damping[6]" valueReference="1006" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.218397"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="damping[7]" valueReference="1007" description="viscous joint friction (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="0.138811"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="coulomb[1]" valueReference="1011" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.589797"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="coulomb[2]" valueReference="1012" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.316128"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="coulomb[3]" valueReference="1013" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.462834"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="coulomb[4]" valueReference="1014" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.484879"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="coulomb[5]" valueReference="1015" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.772254"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="coulomb[6]" valueReference="1016" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.185783"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="coulomb[7]" valueReference="1017" description="Coulomb joint friction level, regularised with tanh(qd / coulomb_velocity_scale) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.023796"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="coulomb_velocity_scale" valueReference="1020" description="rate below which Coulomb friction acts as a viscous damper (coulomb / scale)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="AngularVelocity" min="1e-06" start="0.05"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="stribeck[1]" valueReference="1071" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="stribeck[2]" valueReference="1072" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0.326528"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="stribeck[3]" valueReference="1073" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="stribeck[4]" valueReference="1074" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="stribeck[5]" valueReference="1075" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="1.125001"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="stribeck[6]" valueReference="1076" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="stribeck[7]" valueReference="1077" description="break-away friction above the Coulomb level, decaying as exp(-(qd / stribeck_velocity)^2) (identified on the real arm)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Torque" min="0" start="0"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="stribeck_velocity" valueReference="1080" description="rate over which the Stribeck break-away friction decays" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="AngularVelocity" min="1e-06" start="0.1"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="limit_stiffness" valueReference="1021" description="stiffness of the joint-limit walls" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="limit_damping" valueReference="1022" description="damping of the joint-limit walls, acting only while moving into a wall" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="RotationalDamping" min="0" start="300"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="limits_enabled" valueReference="1023" description="1: joint-limit walls at the URDF limits; 0: no limits" causality="parameter" variability="tunable" initial="exact">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="gravity[1]" valueReference="1031" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="gravity[2]" valueReference="1032" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="gravity[3]" valueReference="1033" description="gravity acceleration in the world frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="payload_mass" valueReference="1041" description="point mass carried at the flange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" start="0"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="payload_com[1]" valueReference="1042" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="payload_com[2]" valueReference="1043" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="payload_com[3]" valueReference="1044" description="position of the payload in the flange frame" causality="parameter" variability="fixed" initial="exact">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="solver" valueReference="1051" description="integration method inside the FMU" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Solver" start="7"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="relative_tolerance" valueReference="1052" description="relative tolerance of the adaptive solvers (fmi2SetupExperiment's tolerance overrides it)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="1" start="1e-06"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="absolute_tolerance" valueReference="1053" description="absolute tolerance of the adaptive solvers [rad, rad/s]" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-16" start="1e-07"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="fixed_step" valueReference="1054" description="step of the fixed-step solvers (rk4, euler)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-09" start="1e-04"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="max_steps" valueReference="1055" description="most internal solver steps in one communication step before a Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" start="100000"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="robot_description" valueReference="1061" description="URDF of the arm: relative to the FMU's resources folder (identified/lwr4plus_identified.urdf: identified on the real arm; kuka_lwr4plus.urdf: the reference, box-approximated inertias), or an absolute path" causality="parameter" variability="fixed" initial="exact">
      <String start="identified/lwr4plus_identified.urdf"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies="43 44 45 46 47 48 49"/>
      <Unknown index="452" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="457" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="458" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="459" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="460" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="461" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="462" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="463" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="464" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="465" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="466" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="467" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="468" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="469" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="470" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="471" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="472" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="473" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="474" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="475" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="476" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="477" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="478" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="479" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="480" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="481" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="482" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="483" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="484" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="485" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="486" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="487" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="488" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="489" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="490" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="491" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="492" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="493" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="494" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="495" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="496" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
      <Unknown index="497" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
