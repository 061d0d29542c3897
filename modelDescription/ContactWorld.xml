<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of ContactWorld by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="ContactWorld" guid="{2e1657cb-a282-7f1e-2419-a042262260f8}" description="Compliant contacts between moving bodies and static obstacles of a scene file: collision shapes (sphere, capsule, cylinder, box; a robot's URDF collision elements), Hunt-Crossley normal force and regularised Coulomb friction. Inputs: each body's CoM pose and twist; outputs: the contact wrench on each body at its CoM in its CoM frame. No state: the outputs follow the inputs directly." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ContactWorld" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
    <SimpleType name="AngularVelocity" description="angular velocity">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    </SimpleType>
    <SimpleType name="Energy" description="energy">
      <Real quantity="Energy" unit="J"/>
    </SimpleType>
    <SimpleType name="Power" description="power">
      <Real quantity="Power" unit="W"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="state changes of the instance (initialization, termination, reset)"/>
    <Category name="logStatusWarning" description="messages of calls returning fmi2Warning"/>
    <Category name="logStatusDiscard" description="messages of calls returning fmi2Discard"/>
    <Category name="logStatusError" description="messages of calls returning fmi2Error (always sent)"/>
    <Category name="logStatusFatal" description="messages of calls returning fmi2Fatal (always sent)"/>
    <Category name="logAll" description="every category"/>
    <Category name="logContacts" description="every contact point (pair, depth, position, normal force) at every evaluation"/>
  </LogCategories>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="body[1].p[1]" valueReference="1" description="position of body 1's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="body[1].p[2]" valueReference="2" description="position of body 1's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="body[1].p[3]" valueReference="3" description="position of body 1's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="body[1].quat[1]" valueReference="4" description="orientation of body 1's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="body[1].quat[2]" valueReference="5" description="orientation of body 1's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="body[1].quat[3]" valueReference="6" description="orientation of body 1's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="body[1].quat[4]" valueReference="7" description="orientation of body 1's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="body[1].w[1]" valueReference="8" description="angular velocity of body 1's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="body[1].w[2]" valueReference="9" description="angular velocity of body 1's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="body[1].w[3]" valueReference="10" description="angular velocity of body 1's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="body[1].v[1]" valueReference="11" description="velocity of body 1's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="body[1].v[2]" valueReference="12" description="velocity of body 1's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="body[1].v[3]" valueReference="13" description="velocity of body 1's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="body[2].p[1]" valueReference="21" description="position of body 2's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="body[2].p[2]" valueReference="22" description="position of body 2's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="body[2].p[3]" valueReference="23" description="position of body 2's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="body[2].quat[1]" valueReference="24" description="orientation of body 2's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="body[2].quat[2]" valueReference="25" description="orientation of body 2's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="body[2].quat[3]" valueReference="26" description="orientation of body 2's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="body[2].quat[4]" valueReference="27" description="orientation of body 2's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="body[2].w[1]" valueReference="28" description="angular velocity of body 2's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="body[2].w[2]" valueReference="29" description="angular velocity of body 2's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="body[2].w[3]" valueReference="30" description="angular velocity of body 2's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="body[2].v[1]" valueReference="31" description="velocity of body 2's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="body[2].v[2]" valueReference="32" description="velocity of body 2's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="body[2].v[3]" valueReference="33" description="velocity of body 2's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="body[3].p[1]" valueReference="41" description="position of body 3's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="body[3].p[2]" valueReference="42" description="position of body 3's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="body[3].p[3]" valueReference="43" description="position of body 3's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="body[3].quat[1]" valueReference="44" description="orientation of body 3's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="body[3].quat[2]" valueReference="45" description="orientation of body 3's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="body[3].quat[3]" valueReference="46" description="orientation of body 3's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="body[3].quat[4]" valueReference="47" description="orientation of body 3's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="body[3].w[1]" valueReference="48" description="angular velocity of body 3's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="body[3].w[2]" valueReference="49" description="angular velocity of body 3's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="body[3].w[3]" valueReference="50" description="angular velocity of body 3's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="body[3].v[1]" valueReference="51" description="velocity of body 3's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="body[3].v[2]" valueReference="52" description="velocity of body 3's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="body[3].v[3]" valueReference="53" description="velocity of body 3's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="body[4].p[1]" valueReference="61" description="position of body 4's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="body[4].p[2]" valueReference="62" description="position of body 4's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="body[4].p[3]" valueReference="63" description="position of body 4's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="body[4].quat[1]" valueReference="64" description="orientation of body 4's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="body[4].quat[2]" valueReference="65" description="orientation of body 4's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="body[4].quat[3]" valueReference="66" description="orientation of body 4's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="body[4].quat[4]" valueReference="67" description="orientation of body 4's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="body[4].w[1]" valueReference="68" description="angular velocity of body 4's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="body[4].w[2]" valueReference="69" description="angular velocity of body 4's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="body[4].w[3]" valueReference="70" description="angular velocity of body 4's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="body[4].v[1]" valueReference="71" description="velocity of body 4's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="body[4].v[2]" valueReference="72" description="velocity of body 4's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="body[4].v[3]" valueReference="73" description="velocity of body 4's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="body[5].p[1]" valueReference="81" description="position of body 5's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="body[5].p[2]" valueReference="82" description="position of body 5's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="body[5].p[3]" valueReference="83" description="position of body 5's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="body[5].quat[1]" valueReference="84" description="orientation of body 5's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="body[5].quat[2]" valueReference="85" description="orientation of body 5's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="body[5].quat[3]" valueReference="86" description="orientation of body 5's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="body[5].quat[4]" valueReference="87" description="orientation of body 5's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="body[5].w[1]" valueReference="88" description="angular velocity of body 5's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="body[5].w[2]" valueReference="89" description="angular velocity of body 5's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="body[5].w[3]" valueReference="90" description="angular velocity of body 5's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="body[5].v[1]" valueReference="91" description="velocity of body 5's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="body[5].v[2]" valueReference="92" description="velocity of body 5's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="body[5].v[3]" valueReference="93" description="velocity of body 5's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="body[6].p[1]" valueReference="101" description="position of body 6's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="body[6].p[2]" valueReference="102" description="position of body 6's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="body[6].p[3]" valueReference="103" description="position of body 6's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="body[6].quat[1]" valueReference="104" description="orientation of body 6's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="body[6].quat[2]" valueReference="105" description="orientation of body 6's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="body[6].quat[3]" valueReference="106" description="orientation of body 6's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="body[6].quat[4]" valueReference="107" description="orientation of body 6's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="body[6].w[1]" valueReference="108" description="angular velocity of body 6's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="body[6].w[2]" valueReference="109" description="angular velocity of body 6's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="body[6].w[3]" valueReference="110" description="angular velocity of body 6's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="body[6].v[1]" valueReference="111" description="velocity of body 6's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="body[6].v[2]" valueReference="112" description="velocity of body 6's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="body[6].v[3]" valueReference="113" description="velocity of body 6's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="body[7].p[1]" valueReference="121" description="position of body 7's CoM frame in the world, axis 1" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="body[7].p[2]" valueReference="122" description="position of body 7's CoM frame in the world, axis 2" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="body[7].p[3]" valueReference="123" description="position of body 7's CoM frame in the world, axis 3" causality="input" variability="continuous">
      <Real declaredType="Position" start="0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="body[7].quat[1]" valueReference="124" description="orientation of body 7's CoM frame in the world, quaternion (w, x, y, z), element 1" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="body[7].quat[2]" valueReference="125" description="orientation of body 7's CoM frame in the world, quaternion (w, x, y, z), element 2" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="body[7].quat[3]" valueReference="126" description="orientation of body 7's CoM frame in the world, quaternion (w, x, y, z), element 3" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="body[7].quat[4]" valueReference="127" description="orientation of body 7's CoM frame in the world, quaternion (w, x, y, z), element 4" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="body[7].w[1]" valueReference="128" description="angular velocity of body 7's CoM frame, in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="body[7].w[2]" valueReference="129" description="angular velocity of body 7's CoM frame, in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="body[7].w[3]" valueReference="130" description="angular velocity of body 7's CoM frame, in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" start="0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="body[7].v[1]" valueReference="131" description="velocity of body 7's CoM frame origin (the CoM), in that frame, axis 1" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="body[7].v[2]" valueReference="132" description="velocity of body 7's CoM frame origin (the CoM), in that frame, axis 2" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="body[7].v[3]" valueReference="133" description="velocity of body 7's CoM frame origin (the CoM), in that frame, axis 3" causality="input" variability="continuous">
      <Real declaredType="Velocity" start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="body[1].t[1]" valueReference="1001" description="contact moment on body 1 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="body[1].t[2]" valueReference="1002" description="contact moment on body 1 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="body[1].t[3]" valueReference="1003" description="contact moment on body 1 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="body[1].f[1]" valueReference="1004" description="contact force on body 1 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="body[1].f[2]" valueReference="1005" description="contact force on body 1 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="body[1].f[3]" valueReference="1006" description="contact force on body 1 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="body[1].contacts" valueReference="1007" description="contact points on body 1" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="body[1].penetration" valueReference="1008" description="deepest overlap of a contact on body 1 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="body[1].normal_force" valueReference="1009" description="sum of the normal forces of the contacts on body 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="body[2].t[1]" valueReference="1021" description="contact moment on body 2 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="body[2].t[2]" valueReference="1022" description="contact moment on body 2 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="body[2].t[3]" valueReference="1023" description="contact moment on body 2 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="body[2].f[1]" valueReference="1024" description="contact force on body 2 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="body[2].f[2]" valueReference="1025" description="contact force on body 2 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="body[2].f[3]" valueReference="1026" description="contact force on body 2 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="body[2].contacts" valueReference="1027" description="contact points on body 2" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="body[2].penetration" valueReference="1028" description="deepest overlap of a contact on body 2 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="body[2].normal_force" valueReference="1029" description="sum of the normal forces of the contacts on body 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="body[3].t[1]" valueReference="1041" description="contact moment on body 3 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="body[3].t[2]" valueReference="1042" description="contact moment on body 3 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="body[3].t[3]" valueReference="1043" description="contact moment on body 3 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="body[3].f[1]" valueReference="1044" description="contact force on body 3 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="body[3].f[2]" valueReference="1045" description="contact force on body 3 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="body[3].f[3]" valueReference="1046" description="contact force on body 3 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="body[3].contacts" valueReference="1047" description="contact points on body 3" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="body[3].penetration" valueReference="1048" description="deepest overlap of a contact on body 3 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="body[3].normal_force" valueReference="1049" description="sum of the normal forces of the contacts on body 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="body[4].t[1]" valueReference="1061" description="contact moment on body 4 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="body[4].t[2]" valueReference="1062" description="contact moment on body 4 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="body[4].t[3]" valueReference="1063" description="contact moment on body 4 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="body[4].f[1]" valueReference="1064" description="contact force on body 4 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="body[4].f[2]" valueReference="1065" description="contact force on body 4 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="body[4].f[3]" valueReference="1066" description="contact force on body 4 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="body[4].contacts" valueReference="1067" description="contact points on body 4" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="body[4].penetration" valueReference="1068" description="deepest overlap of a contact on body 4 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="body[4].normal_force" valueReference="1069" description="sum of the normal forces of the contacts on body 4" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="body[5].t[1]" valueReference="1081" description="contact moment on body 5 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="body[5].t[2]" valueReference="1082" description="contact moment on body 5 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="body[5].t[3]" valueReference="1083" description="contact moment on body 5 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="body[5].f[1]" valueReference="1084" description="contact force on body 5 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="body[5].f[2]" valueReference="1085" description="contact force on body 5 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="body[5].f[3]" valueReference="1086" description="contact force on body 5 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="body[5].contacts" valueReference="1087" description="contact points on body 5" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="body[5].penetration" valueReference="1088" description="deepest overlap of a contact on body 5 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="body[5].normal_force" valueReference="1089" description="sum of the normal forces of the contacts on body 5" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="body[6].t[1]" valueReference="1101" description="contact moment on body 6 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="body[6].t[2]" valueReference="1102" description="contact moment on body 6 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="body[6].t[3]" valueReference="1103" description="contact moment on body 6 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="body[6].f[1]" valueReference="1104" description="contact force on body 6 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="body[6].f[2]" valueReference="1105" description="contact force on body 6 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="body[6].f[3]" valueReference="1106" description="contact force on body 6 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="body[6].contacts" valueReference="1107" description="contact points on body 6" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="body[6].penetration" valueReference="1108" description="deepest overlap of a contact on body 6 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="body[6].normal_force" valueReference="1109" description="sum of the normal forces of the contacts on body 6" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="body[7].t[1]" valueReference="1121" description="contact moment on body 7 about its CoM, CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="body[7].t[2]" valueReference="1122" description="contact moment on body 7 about its CoM, CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="body[7].t[3]" valueReference="1123" description="contact moment on body 7 about its CoM, CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Torque"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="body[7].f[1]" valueReference="1124" description="contact force on body 7 (acting at its CoM with the moment), CoM frame axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="body[7].f[2]" valueReference="1125" description="contact force on body 7 (acting at its CoM with the moment), CoM frame axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="body[7].f[3]" valueReference="1126" description="contact force on body 7 (acting at its CoM with the moment), CoM frame axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="body[7].contacts" valueReference="1127" description="contact points on body 7" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="body[7].penetration" valueReference="1128" description="deepest overlap of a contact on body 7 (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="body[7].normal_force" valueReference="1129" description="sum of the normal forces of the contacts on body 7" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="contacts" valueReference="2001" description="contact points in the scene" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="max_penetration" valueReference="2002" description="deepest overlap of any contact (0 without contact)" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="total_normal_force" valueReference="2003" description="sum of the normal forces of all contacts" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Force"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="elastic_energy" valueReference="2004" description="energy stored in the contact springs, k d^(n+1) / (n+1) summed over the contacts" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Energy"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="dissipated_power" valueReference="2005" description="power dissipated by contact damping and friction, &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Power"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="contact_stiffness" valueReference="3001" description="Hunt-Crossley stiffness k [N/m^n]: normal force k d^n (1 + c dd/dt) at depth d" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="contact_exponent" valueReference="3002" description="Hunt-Crossley exponent n (1: linear spring, 1.5: Hertz)" causality="parameter" variability="tunable" initial="exact">
      <Real min="1" start="1"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="contact_damping" valueReference="3003" description="Hunt-Crossley damping c; the coefficient of restitution is about 1 - 2/3 c v at impact speed v" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="friction_coefficient" valueReference="3004" description="Coulomb friction coefficient mu" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="friction_velocity" valueReference="3005" description="sliding speed of the friction regularisation: mu f_n tanh(|v_t| / friction_velocity)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Velocity" min="1e-09" start="0.001"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="scene" valueReference="3011" description="scene file (bodies, shapes, obstacles), relative to the FMU's resources folder or absolute" causality="parameter" variability="fixed" initial="exact">
      <String start="scenes/lwr_table.xml"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="92" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
