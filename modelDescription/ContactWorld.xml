<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table of ContactWorld by its modelDescription generator; do not edit. -->
<fmiModelDescription fmiVersion="2.0" modelName="ContactWorld" guid="{9af3eb99-a87b-f645-8793-139b117cbe02}" description="Compliant contacts between moving bodies and static obstacles of a scene file: collision shapes (sphere, capsule, cylinder, box; a robot's URDF collision elements), Hunt-Crossley normal force and regularised Coulomb friction. Inputs: each body's CoM pose and twist; outputs: the contact wrench on each body at its CoM in its CoM frame. No state: the outputs follow the inputs directly." author="lwr-cosim" version="1.0.0" generationTool="lwr-cosim fmi2 glue" variableNamingConvention="structured">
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
    <ScalarVariable name="contact_law.stiffness" valueReference="4001" description="the contact law's stiffness (the parameter), for a body that integrates the contacts itself" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="contact_law.exponent" valueReference="4002" description="the contact law's exponent (the parameter), for a body that integrates the contacts itself" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="contact_law.damping" valueReference="4003" description="the contact law's damping (the parameter), for a body that integrates the contacts itself" causality="output" variability="continuous" initial="calculated">
      <Real unit="s/m"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="contact_law.friction_coefficient" valueReference="4004" description="the contact law's friction_coefficient (the parameter), for a body that integrates the contacts itself" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="contact_law.friction_velocity" valueReference="4005" description="the contact law's friction_velocity (the parameter), for a body that integrates the contacts itself" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="body[1].contact[1].depth" valueReference="5001" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 1, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="body[1].contact[1].point[1]" valueReference="5002" description="contact point of contact slot 1 of body 1, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="body[1].contact[1].point[2]" valueReference="5003" description="contact point of contact slot 1 of body 1, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="body[1].contact[1].point[3]" valueReference="5004" description="contact point of contact slot 1 of body 1, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="body[1].contact[1].normal[1]" valueReference="5005" description="unit normal of contact slot 1 of body 1 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="body[1].contact[1].normal[2]" valueReference="5006" description="unit normal of contact slot 1 of body 1 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="body[1].contact[1].normal[3]" valueReference="5007" description="unit normal of contact slot 1 of body 1 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="body[1].contact[1].other_velocity[1]" valueReference="5008" description="velocity of the other side's point of contact slot 1 of body 1, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="body[1].contact[1].other_velocity[2]" valueReference="5009" description="velocity of the other side's point of contact slot 1 of body 1, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="body[1].contact[1].other_velocity[3]" valueReference="5010" description="velocity of the other side's point of contact slot 1 of body 1, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="body[1].contact[2].depth" valueReference="5011" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 1, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="body[1].contact[2].point[1]" valueReference="5012" description="contact point of contact slot 2 of body 1, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="body[1].contact[2].point[2]" valueReference="5013" description="contact point of contact slot 2 of body 1, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="body[1].contact[2].point[3]" valueReference="5014" description="contact point of contact slot 2 of body 1, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="body[1].contact[2].normal[1]" valueReference="5015" description="unit normal of contact slot 2 of body 1 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="body[1].contact[2].normal[2]" valueReference="5016" description="unit normal of contact slot 2 of body 1 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="body[1].contact[2].normal[3]" valueReference="5017" description="unit normal of contact slot 2 of body 1 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="body[1].contact[2].other_velocity[1]" valueReference="5018" description="velocity of the other side's point of contact slot 2 of body 1, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="body[1].contact[2].other_velocity[2]" valueReference="5019" description="velocity of the other side's point of contact slot 2 of body 1, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="body[1].contact[2].other_velocity[3]" valueReference="5020" description="velocity of the other side's point of contact slot 2 of body 1, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="body[1].contact[3].depth" valueReference="5021" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 1, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="body[1].contact[3].point[1]" valueReference="5022" description="contact point of contact slot 3 of body 1, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="body[1].contact[3].point[2]" valueReference="5023" description="contact point of contact slot 3 of body 1, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="body[1].contact[3].point[3]" valueReference="5024" description="contact point of contact slot 3 of body 1, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="body[1].contact[3].normal[1]" valueReference="5025" description="unit normal of contact slot 3 of body 1 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="body[1].contact[3].normal[2]" valueReference="5026" description="unit normal of contact slot 3 of body 1 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="body[1].contact[3].normal[3]" valueReference="5027" description="unit normal of contact slot 3 of body 1 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="body[1].contact[3].other_velocity[1]" valueReference="5028" description="velocity of the other side's point of contact slot 3 of body 1, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="body[1].contact[3].other_velocity[2]" valueReference="5029" description="velocity of the other side's point of contact slot 3 of body 1, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="body[1].contact[3].other_velocity[3]" valueReference="5030" description="velocity of the other side's point of contact slot 3 of body 1, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="body[1].contact[4].depth" valueReference="5031" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 1, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="body[1].contact[4].point[1]" valueReference="5032" description="contact point of contact slot 4 of body 1, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="body[1].contact[4].point[2]" valueReference="5033" description="contact point of contact slot 4 of body 1, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="body[1].contact[4].point[3]" valueReference="5034" description="contact point of contact slot 4 of body 1, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="body[1].contact[4].normal[1]" valueReference="5035" description="unit normal of contact slot 4 of body 1 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="body[1].contact[4].normal[2]" valueReference="5036" description="unit normal of contact slot 4 of body 1 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="body[1].contact[4].normal[3]" valueReference="5037" description="unit normal of contact slot 4 of body 1 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="body[1].contact[4].other_velocity[1]" valueReference="5038" description="velocity of the other side's point of contact slot 4 of body 1, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="body[1].contact[4].other_velocity[2]" valueReference="5039" description="velocity of the other side's point of contact slot 4 of body 1, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="body[1].contact[4].other_velocity[3]" valueReference="5040" description="velocity of the other side's point of contact slot 4 of body 1, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="body[2].contact[1].depth" valueReference="5101" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 2, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="body[2].contact[1].point[1]" valueReference="5102" description="contact point of contact slot 1 of body 2, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="body[2].contact[1].point[2]" valueReference="5103" description="contact point of contact slot 1 of body 2, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="body[2].contact[1].point[3]" valueReference="5104" description="contact point of contact slot 1 of body 2, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="body[2].contact[1].normal[1]" valueReference="5105" description="unit normal of contact slot 1 of body 2 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="body[2].contact[1].normal[2]" valueReference="5106" description="unit normal of contact slot 1 of body 2 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="body[2].contact[1].normal[3]" valueReference="5107" description="unit normal of contact slot 1 of body 2 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="body[2].contact[1].other_velocity[1]" valueReference="5108" description="velocity of the other side's point of contact slot 1 of body 2, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="body[2].contact[1].other_velocity[2]" valueReference="5109" description="velocity of the other side's point of contact slot 1 of body 2, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="body[2].contact[1].other_velocity[3]" valueReference="5110" description="velocity of the other side's point of contact slot 1 of body 2, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="body[2].contact[2].depth" valueReference="5111" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 2, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="body[2].contact[2].point[1]" valueReference="5112" description="contact point of contact slot 2 of body 2, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="body[2].contact[2].point[2]" valueReference="5113" description="contact point of contact slot 2 of body 2, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="body[2].contact[2].point[3]" valueReference="5114" description="contact point of contact slot 2 of body 2, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="body[2].contact[2].normal[1]" valueReference="5115" description="unit normal of contact slot 2 of body 2 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="body[2].contact[2].normal[2]" valueReference="5116" description="unit normal of contact slot 2 of body 2 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="body[2].contact[2].normal[3]" valueReference="5117" description="unit normal of contact slot 2 of body 2 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="body[2].contact[2].other_velocity[1]" valueReference="5118" description="velocity of the other side's point of contact slot 2 of body 2, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="body[2].contact[2].other_velocity[2]" valueReference="5119" description="velocity of the other side's point of contact slot 2 of body 2, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="body[2].contact[2].other_velocity[3]" valueReference="5120" description="velocity of the other side's point of contact slot 2 of body 2, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="body[2].contact[3].depth" valueReference="5121" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 2, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="body[2].contact[3].point[1]" valueReference="5122" description="contact point of contact slot 3 of body 2, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="body[2].contact[3].point[2]" valueReference="5123" description="contact point of contact slot 3 of body 2, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="body[2].contact[3].point[3]" valueReference="5124" description="contact point of contact slot 3 of body 2, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="body[2].contact[3].normal[1]" valueReference="5125" description="unit normal of contact slot 3 of body 2 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="body[2].contact[3].normal[2]" valueReference="5126" description="unit normal of contact slot 3 of body 2 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="body[2].contact[3].normal[3]" valueReference="5127" description="unit normal of contact slot 3 of body 2 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="body[2].contact[3].other_velocity[1]" valueReference="5128" description="velocity of the other side's point of contact slot 3 of body 2, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="body[2].contact[3].other_velocity[2]" valueReference="5129" description="velocity of the other side's point of contact slot 3 of body 2, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="body[2].contact[3].other_velocity[3]" valueReference="5130" description="velocity of the other side's point of contact slot 3 of body 2, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="body[2].contact[4].depth" valueReference="5131" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 2, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="body[2].contact[4].point[1]" valueReference="5132" description="contact point of contact slot 4 of body 2, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="body[2].contact[4].point[2]" valueReference="5133" description="contact point of contact slot 4 of body 2, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="body[2].contact[4].point[3]" valueReference="5134" description="contact point of contact slot 4 of body 2, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="body[2].contact[4].normal[1]" valueReference="5135" description="unit normal of contact slot 4 of body 2 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="body[2].contact[4].normal[2]" valueReference="5136" description="unit normal of contact slot 4 of body 2 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="body[2].contact[4].normal[3]" valueReference="5137" description="unit normal of contact slot 4 of body 2 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="body[2].contact[4].other_velocity[1]" valueReference="5138" description="velocity of the other side's point of contact slot 4 of body 2, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="body[2].contact[4].other_velocity[2]" valueReference="5139" description="velocity of the other side's point of contact slot 4 of body 2, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="body[2].contact[4].other_velocity[3]" valueReference="5140" description="velocity of the other side's point of contact slot 4 of body 2, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="body[3].contact[1].depth" valueReference="5201" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 3, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="body[3].contact[1].point[1]" valueReference="5202" description="contact point of contact slot 1 of body 3, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="body[3].contact[1].point[2]" valueReference="5203" description="contact point of contact slot 1 of body 3, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="body[3].contact[1].point[3]" valueReference="5204" description="contact point of contact slot 1 of body 3, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="body[3].contact[1].normal[1]" valueReference="5205" description="unit normal of contact slot 1 of body 3 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="body[3].contact[1].normal[2]" valueReference="5206" description="unit normal of contact slot 1 of body 3 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="body[3].contact[1].normal[3]" valueReference="5207" description="unit normal of contact slot 1 of body 3 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="body[3].contact[1].other_velocity[1]" valueReference="5208" description="velocity of the other side's point of contact slot 1 of body 3, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="body[3].contact[1].other_velocity[2]" valueReference="5209" description="velocity of the other side's point of contact slot 1 of body 3, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="body[3].contact[1].other_velocity[3]" valueReference="5210" description="velocity of the other side's point of contact slot 1 of body 3, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="body[3].contact[2].depth" valueReference="5211" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 3, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="body[3].contact[2].point[1]" valueReference="5212" description="contact point of contact slot 2 of body 3, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="body[3].contact[2].point[2]" valueReference="5213" description="contact point of contact slot 2 of body 3, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="body[3].contact[2].point[3]" valueReference="5214" description="contact point of contact slot 2 of body 3, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="body[3].contact[2].normal[1]" valueReference="5215" description="unit normal of contact slot 2 of body 3 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="body[3].contact[2].normal[2]" valueReference="5216" description="unit normal of contact slot 2 of body 3 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="body[3].contact[2].normal[3]" valueReference="5217" description="unit normal of contact slot 2 of body 3 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="body[3].contact[2].other_velocity[1]" valueReference="5218" description="velocity of the other side's point of contact slot 2 of body 3, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="body[3].contact[2].other_velocity[2]" valueReference="5219" description="velocity of the other side's point of contact slot 2 of body 3, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="body[3].contact[2].other_velocity[3]" valueReference="5220" description="velocity of the other side's point of contact slot 2 of body 3, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="body[3].contact[3].depth" valueReference="5221" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 3, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="body[3].contact[3].point[1]" valueReference="5222" description="contact point of contact slot 3 of body 3, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="body[3].contact[3].point[2]" valueReference="5223" description="contact point of contact slot 3 of body 3, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="body[3].contact[3].point[3]" valueReference="5224" description="contact point of contact slot 3 of body 3, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="body[3].contact[3].normal[1]" valueReference="5225" description="unit normal of contact slot 3 of body 3 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="body[3].contact[3].normal[2]" valueReference="5226" description="unit normal of contact slot 3 of body 3 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="body[3].contact[3].normal[3]" valueReference="5227" description="unit normal of contact slot 3 of body 3 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="body[3].contact[3].other_velocity[1]" valueReference="5228" description="velocity of the other side's point of contact slot 3 of body 3, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="body[3].contact[3].other_velocity[2]" valueReference="5229" description="velocity of the other side's point of contact slot 3 of body 3, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="body[3].contact[3].other_velocity[3]" valueReference="5230" description="velocity of the other side's point of contact slot 3 of body 3, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="body[3].contact[4].depth" valueReference="5231" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 3, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="body[3].contact[4].point[1]" valueReference="5232" description="contact point of contact slot 4 of body 3, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="body[3].contact[4].point[2]" valueReference="5233" description="contact point of contact slot 4 of body 3, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="body[3].contact[4].point[3]" valueReference="5234" description="contact point of contact slot 4 of body 3, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="body[3].contact[4].normal[1]" valueReference="5235" description="unit normal of contact slot 4 of body 3 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="body[3].contact[4].normal[2]" valueReference="5236" description="unit normal of contact slot 4 of body 3 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="body[3].contact[4].normal[3]" valueReference="5237" description="unit normal of contact slot 4 of body 3 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="body[3].contact[4].other_velocity[1]" valueReference="5238" description="velocity of the other side's point of contact slot 4 of body 3, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="body[3].contact[4].other_velocity[2]" valueReference="5239" description="velocity of the other side's point of contact slot 4 of body 3, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="body[3].contact[4].other_velocity[3]" valueReference="5240" description="velocity of the other side's point of contact slot 4 of body 3, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="body[4].contact[1].depth" valueReference="5301" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 4, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="body[4].contact[1].point[1]" valueReference="5302" description="contact point of contact slot 1 of body 4, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="body[4].contact[1].point[2]" valueReference="5303" description="contact point of contact slot 1 of body 4, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="body[4].contact[1].point[3]" valueReference="5304" description="contact point of contact slot 1 of body 4, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="body[4].contact[1].normal[1]" valueReference="5305" description="unit normal of contact slot 1 of body 4 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="body[4].contact[1].normal[2]" valueReference="5306" description="unit normal of contact slot 1 of body 4 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="body[4].contact[1].normal[3]" valueReference="5307" description="unit normal of contact slot 1 of body 4 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="body[4].contact[1].other_velocity[1]" valueReference="5308" description="velocity of the other side's point of contact slot 1 of body 4, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="body[4].contact[1].other_velocity[2]" valueReference="5309" description="velocity of the other side's point of contact slot 1 of body 4, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="body[4].contact[1].other_velocity[3]" valueReference="5310" description="velocity of the other side's point of contact slot 1 of body 4, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="body[4].contact[2].depth" valueReference="5311" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 4, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="body[4].contact[2].point[1]" valueReference="5312" description="contact point of contact slot 2 of body 4, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="body[4].contact[2].point[2]" valueReference="5313" description="contact point of contact slot 2 of body 4, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="body[4].contact[2].point[3]" valueReference="5314" description="contact point of contact slot 2 of body 4, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="body[4].contact[2].normal[1]" valueReference="5315" description="unit normal of contact slot 2 of body 4 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="body[4].contact[2].normal[2]" valueReference="5316" description="unit normal of contact slot 2 of body 4 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="body[4].contact[2].normal[3]" valueReference="5317" description="unit normal of contact slot 2 of body 4 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="body[4].contact[2].other_velocity[1]" valueReference="5318" description="velocity of the other side's point of contact slot 2 of body 4, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="body[4].contact[2].other_velocity[2]" valueReference="5319" description="velocity of the other side's point of contact slot 2 of body 4, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="body[4].contact[2].other_velocity[3]" valueReference="5320" description="velocity of the other side's point of contact slot 2 of body 4, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="body[4].contact[3].depth" valueReference="5321" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 4, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="body[4].contact[3].point[1]" valueReference="5322" description="contact point of contact slot 3 of body 4, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="body[4].contact[3].point[2]" valueReference="5323" description="contact point of contact slot 3 of body 4, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="body[4].contact[3].point[3]" valueReference="5324" description="contact point of contact slot 3 of body 4, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="body[4].contact[3].normal[1]" valueReference="5325" description="unit normal of contact slot 3 of body 4 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="body[4].contact[3].normal[2]" valueReference="5326" description="unit normal of contact slot 3 of body 4 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="body[4].contact[3].normal[3]" valueReference="5327" description="unit normal of contact slot 3 of body 4 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="body[4].contact[3].other_velocity[1]" valueReference="5328" description="velocity of the other side's point of contact slot 3 of body 4, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="body[4].contact[3].other_velocity[2]" valueReference="5329" description="velocity of the other side's point of contact slot 3 of body 4, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="body[4].contact[3].other_velocity[3]" valueReference="5330" description="velocity of the other side's point of contact slot 3 of body 4, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="body[4].contact[4].depth" valueReference="5331" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 4, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="body[4].contact[4].point[1]" valueReference="5332" description="contact point of contact slot 4 of body 4, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="body[4].contact[4].point[2]" valueReference="5333" description="contact point of contact slot 4 of body 4, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="body[4].contact[4].point[3]" valueReference="5334" description="contact point of contact slot 4 of body 4, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="body[4].contact[4].normal[1]" valueReference="5335" description="unit normal of contact slot 4 of body 4 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="body[4].contact[4].normal[2]" valueReference="5336" description="unit normal of contact slot 4 of body 4 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="body[4].contact[4].normal[3]" valueReference="5337" description="unit normal of contact slot 4 of body 4 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="body[4].contact[4].other_velocity[1]" valueReference="5338" description="velocity of the other side's point of contact slot 4 of body 4, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="body[4].contact[4].other_velocity[2]" valueReference="5339" description="velocity of the other side's point of contact slot 4 of body 4, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="body[4].contact[4].other_velocity[3]" valueReference="5340" description="velocity of the other side's point of contact slot 4 of body 4, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="body[5].contact[1].depth" valueReference="5401" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 5, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="body[5].contact[1].point[1]" valueReference="5402" description="contact point of contact slot 1 of body 5, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="body[5].contact[1].point[2]" valueReference="5403" description="contact point of contact slot 1 of body 5, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="body[5].contact[1].point[3]" valueReference="5404" description="contact point of contact slot 1 of body 5, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="body[5].contact[1].normal[1]" valueReference="5405" description="unit normal of contact slot 1 of body 5 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="body[5].contact[1].normal[2]" valueReference="5406" description="unit normal of contact slot 1 of body 5 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="body[5].contact[1].normal[3]" valueReference="5407" description="unit normal of contact slot 1 of body 5 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="body[5].contact[1].other_velocity[1]" valueReference="5408" description="velocity of the other side's point of contact slot 1 of body 5, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="body[5].contact[1].other_velocity[2]" valueReference="5409" description="velocity of the other side's point of contact slot 1 of body 5, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="body[5].contact[1].other_velocity[3]" valueReference="5410" description="velocity of the other side's point of contact slot 1 of body 5, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="body[5].contact[2].depth" valueReference="5411" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 5, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="body[5].contact[2].point[1]" valueReference="5412" description="contact point of contact slot 2 of body 5, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="body[5].contact[2].point[2]" valueReference="5413" description="contact point of contact slot 2 of body 5, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="body[5].contact[2].point[3]" valueReference="5414" description="contact point of contact slot 2 of body 5, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="body[5].contact[2].normal[1]" valueReference="5415" description="unit normal of contact slot 2 of body 5 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="body[5].contact[2].normal[2]" valueReference="5416" description="unit normal of contact slot 2 of body 5 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="body[5].contact[2].normal[3]" valueReference="5417" description="unit normal of contact slot 2 of body 5 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="body[5].contact[2].other_velocity[1]" valueReference="5418" description="velocity of the other side's point of contact slot 2 of body 5, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="body[5].contact[2].other_velocity[2]" valueReference="5419" description="velocity of the other side's point of contact slot 2 of body 5, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="body[5].contact[2].other_velocity[3]" valueReference="5420" description="velocity of the other side's point of contact slot 2 of body 5, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="body[5].contact[3].depth" valueReference="5421" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 5, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="body[5].contact[3].point[1]" valueReference="5422" description="contact point of contact slot 3 of body 5, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="body[5].contact[3].point[2]" valueReference="5423" description="contact point of contact slot 3 of body 5, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="body[5].contact[3].point[3]" valueReference="5424" description="contact point of contact slot 3 of body 5, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="body[5].contact[3].normal[1]" valueReference="5425" description="unit normal of contact slot 3 of body 5 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="body[5].contact[3].normal[2]" valueReference="5426" description="unit normal of contact slot 3 of body 5 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="body[5].contact[3].normal[3]" valueReference="5427" description="unit normal of contact slot 3 of body 5 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="body[5].contact[3].other_velocity[1]" valueReference="5428" description="velocity of the other side's point of contact slot 3 of body 5, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="body[5].contact[3].other_velocity[2]" valueReference="5429" description="velocity of the other side's point of contact slot 3 of body 5, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="body[5].contact[3].other_velocity[3]" valueReference="5430" description="velocity of the other side's point of contact slot 3 of body 5, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="body[5].contact[4].depth" valueReference="5431" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 5, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="body[5].contact[4].point[1]" valueReference="5432" description="contact point of contact slot 4 of body 5, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="body[5].contact[4].point[2]" valueReference="5433" description="contact point of contact slot 4 of body 5, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="body[5].contact[4].point[3]" valueReference="5434" description="contact point of contact slot 4 of body 5, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="body[5].contact[4].normal[1]" valueReference="5435" description="unit normal of contact slot 4 of body 5 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="body[5].contact[4].normal[2]" valueReference="5436" description="unit normal of contact slot 4 of body 5 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="body[5].contact[4].normal[3]" valueReference="5437" description="unit normal of contact slot 4 of body 5 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="body[5].contact[4].other_velocity[1]" valueReference="5438" description="velocity of the other side's point of contact slot 4 of body 5, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="body[5].contact[4].other_velocity[2]" valueReference="5439" description="velocity of the other side's point of contact slot 4 of body 5, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="body[5].contact[4].other_velocity[3]" valueReference="5440" description="velocity of the other side's point of contact slot 4 of body 5, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="body[6].contact[1].depth" valueReference="5501" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 6, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="body[6].contact[1].point[1]" valueReference="5502" description="contact point of contact slot 1 of body 6, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="body[6].contact[1].point[2]" valueReference="5503" description="contact point of contact slot 1 of body 6, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="body[6].contact[1].point[3]" valueReference="5504" description="contact point of contact slot 1 of body 6, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="body[6].contact[1].normal[1]" valueReference="5505" description="unit normal of contact slot 1 of body 6 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="body[6].contact[1].normal[2]" valueReference="5506" description="unit normal of contact slot 1 of body 6 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="body[6].contact[1].normal[3]" valueReference="5507" description="unit normal of contact slot 1 of body 6 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="body[6].contact[1].other_velocity[1]" valueReference="5508" description="velocity of the other side's point of contact slot 1 of body 6, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="body[6].contact[1].other_velocity[2]" valueReference="5509" description="velocity of the other side's point of contact slot 1 of body 6, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="body[6].contact[1].other_velocity[3]" valueReference="5510" description="velocity of the other side's point of contact slot 1 of body 6, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="body[6].contact[2].depth" valueReference="5511" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 6, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="body[6].contact[2].point[1]" valueReference="5512" description="contact point of contact slot 2 of body 6, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="body[6].contact[2].point[2]" valueReference="5513" description="contact point of contact slot 2 of body 6, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="body[6].contact[2].point[3]" valueReference="5514" description="contact point of contact slot 2 of body 6, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="body[6].contact[2].normal[1]" valueReference="5515" description="unit normal of contact slot 2 of body 6 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="body[6].contact[2].normal[2]" valueReference="5516" description="unit normal of contact slot 2 of body 6 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="body[6].contact[2].normal[3]" valueReference="5517" description="unit normal of contact slot 2 of body 6 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="body[6].contact[2].other_velocity[1]" valueReference="5518" description="velocity of the other side's point of contact slot 2 of body 6, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="body[6].contact[2].other_velocity[2]" valueReference="5519" description="velocity of the other side's point of contact slot 2 of body 6, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="body[6].contact[2].other_velocity[3]" valueReference="5520" description="velocity of the other side's point of contact slot 2 of body 6, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="body[6].contact[3].depth" valueReference="5521" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 6, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="body[6].contact[3].point[1]" valueReference="5522" description="contact point of contact slot 3 of body 6, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="body[6].contact[3].point[2]" valueReference="5523" description="contact point of contact slot 3 of body 6, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="body[6].contact[3].point[3]" valueReference="5524" description="contact point of contact slot 3 of body 6, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="body[6].contact[3].normal[1]" valueReference="5525" description="unit normal of contact slot 3 of body 6 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="body[6].contact[3].normal[2]" valueReference="5526" description="unit normal of contact slot 3 of body 6 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="body[6].contact[3].normal[3]" valueReference="5527" description="unit normal of contact slot 3 of body 6 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="body[6].contact[3].other_velocity[1]" valueReference="5528" description="velocity of the other side's point of contact slot 3 of body 6, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="body[6].contact[3].other_velocity[2]" valueReference="5529" description="velocity of the other side's point of contact slot 3 of body 6, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="body[6].contact[3].other_velocity[3]" valueReference="5530" description="velocity of the other side's point of contact slot 3 of body 6, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="body[6].contact[4].depth" valueReference="5531" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 6, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="body[6].contact[4].point[1]" valueReference="5532" description="contact point of contact slot 4 of body 6, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="body[6].contact[4].point[2]" valueReference="5533" description="contact point of contact slot 4 of body 6, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="body[6].contact[4].point[3]" valueReference="5534" description="contact point of contact slot 4 of body 6, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="body[6].contact[4].normal[1]" valueReference="5535" description="unit normal of contact slot 4 of body 6 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="body[6].contact[4].normal[2]" valueReference="5536" description="unit normal of contact slot 4 of body 6 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="body[6].contact[4].normal[3]" valueReference="5537" description="unit normal of contact slot 4 of body 6 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="body[6].contact[4].other_velocity[1]" valueReference="5538" description="velocity of the other side's point of contact slot 4 of body 6, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="body[6].contact[4].other_velocity[2]" valueReference="5539" description="velocity of the other side's point of contact slot 4 of body 6, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="body[6].contact[4].other_velocity[3]" valueReference="5540" description="velocity of the other side's point of contact slot 4 of body 6, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="body[7].contact[1].depth" valueReference="5601" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 1 of body 7, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="body[7].contact[1].point[1]" valueReference="5602" description="contact point of contact slot 1 of body 7, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="body[7].contact[1].point[2]" valueReference="5603" description="contact point of contact slot 1 of body 7, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="body[7].contact[1].point[3]" valueReference="5604" description="contact point of contact slot 1 of body 7, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="body[7].contact[1].normal[1]" valueReference="5605" description="unit normal of contact slot 1 of body 7 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="body[7].contact[1].normal[2]" valueReference="5606" description="unit normal of contact slot 1 of body 7 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="body[7].contact[1].normal[3]" valueReference="5607" description="unit normal of contact slot 1 of body 7 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="body[7].contact[1].other_velocity[1]" valueReference="5608" description="velocity of the other side's point of contact slot 1 of body 7, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="body[7].contact[1].other_velocity[2]" valueReference="5609" description="velocity of the other side's point of contact slot 1 of body 7, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="body[7].contact[1].other_velocity[3]" valueReference="5610" description="velocity of the other side's point of contact slot 1 of body 7, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="body[7].contact[2].depth" valueReference="5611" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 2 of body 7, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="body[7].contact[2].point[1]" valueReference="5612" description="contact point of contact slot 2 of body 7, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="body[7].contact[2].point[2]" valueReference="5613" description="contact point of contact slot 2 of body 7, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="body[7].contact[2].point[3]" valueReference="5614" description="contact point of contact slot 2 of body 7, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="body[7].contact[2].normal[1]" valueReference="5615" description="unit normal of contact slot 2 of body 7 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="body[7].contact[2].normal[2]" valueReference="5616" description="unit normal of contact slot 2 of body 7 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="body[7].contact[2].normal[3]" valueReference="5617" description="unit normal of contact slot 2 of body 7 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="body[7].contact[2].other_velocity[1]" valueReference="5618" description="velocity of the other side's point of contact slot 2 of body 7, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="body[7].contact[2].other_velocity[2]" valueReference="5619" description="velocity of the other side's point of contact slot 2 of body 7, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="body[7].contact[2].other_velocity[3]" valueReference="5620" description="velocity of the other side's point of contact slot 2 of body 7, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="body[7].contact[3].depth" valueReference="5621" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 3 of body 7, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="body[7].contact[3].point[1]" valueReference="5622" description="contact point of contact slot 3 of body 7, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="body[7].contact[3].point[2]" valueReference="5623" description="contact point of contact slot 3 of body 7, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="body[7].contact[3].point[3]" valueReference="5624" description="contact point of contact slot 3 of body 7, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="body[7].contact[3].normal[1]" valueReference="5625" description="unit normal of contact slot 3 of body 7 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="body[7].contact[3].normal[2]" valueReference="5626" description="unit normal of contact slot 3 of body 7 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="body[7].contact[3].normal[3]" valueReference="5627" description="unit normal of contact slot 3 of body 7 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="body[7].contact[3].other_velocity[1]" valueReference="5628" description="velocity of the other side's point of contact slot 3 of body 7, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="body[7].contact[3].other_velocity[2]" valueReference="5629" description="velocity of the other side's point of contact slot 3 of body 7, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="body[7].contact[3].other_velocity[3]" valueReference="5630" description="velocity of the other side's point of contact slot 3 of body 7, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="body[7].contact[4].depth" valueReference="5631" description="overlap (&gt; 0) or minus the gap (&lt;= 0) of contact slot 4 of body 7, deepest first" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="body[7].contact[4].point[1]" valueReference="5632" description="contact point of contact slot 4 of body 7, fixed to the body, in its CoM frame, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="body[7].contact[4].point[2]" valueReference="5633" description="contact point of contact slot 4 of body 7, fixed to the body, in its CoM frame, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="body[7].contact[4].point[3]" valueReference="5634" description="contact point of contact slot 4 of body 7, fixed to the body, in its CoM frame, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Position"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="body[7].contact[4].normal[1]" valueReference="5635" description="unit normal of contact slot 4 of body 7 towards the body, in the world (zero: slot empty), axis 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="body[7].contact[4].normal[2]" valueReference="5636" description="unit normal of contact slot 4 of body 7 towards the body, in the world (zero: slot empty), axis 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="body[7].contact[4].normal[3]" valueReference="5637" description="unit normal of contact slot 4 of body 7 towards the body, in the world (zero: slot empty), axis 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="body[7].contact[4].other_velocity[1]" valueReference="5638" description="velocity of the other side's point of contact slot 4 of body 7, in the world, axis 1" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="body[7].contact[4].other_velocity[2]" valueReference="5639" description="velocity of the other side's point of contact slot 4 of body 7, in the world, axis 2" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="body[7].contact[4].other_velocity[3]" valueReference="5640" description="velocity of the other side's point of contact slot 4 of body 7, in the world, axis 3" causality="output" variability="continuous" initial="calculated">
      <Real declaredType="Velocity"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="unslotted_contacts" valueReference="2006" description="contacts (touching or speculative) that found no slot: held in the plain wrench over a step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="speculative_margin" valueReference="3006" description="shapes closer than this fill contact slots before they touch (contacts that may begin within a step)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Position" min="0" start="0.005"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="contact_stiffness" valueReference="3001" description="Hunt-Crossley stiffness k [N/m^n]: normal force k d^n (1 + c dd/dt) at depth d" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" start="1e+06"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="contact_exponent" valueReference="3002" description="Hunt-Crossley exponent n (1: linear spring, 1.5: Hertz)" causality="parameter" variability="tunable" initial="exact">
      <Real min="1" start="1"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="contact_damping" valueReference="3003" description="Hunt-Crossley damping c; the coefficient of restitution is about 1 - 2/3 c v at impact speed v" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s/m" min="0" start="1"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="friction_coefficient" valueReference="3004" description="Coulomb friction coefficient mu" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" start="0.5"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="friction_velocity" valueReference="3005" description="sliding speed of the friction regularisation: mu f_n tanh(|v_t| / friction_velocity)" causality="parameter" variability="tunable" initial="exact">
      <Real declaredType="Velocity" min="1e-09" start="0.001"/>
    </ScalarVariable>
    <!-- 452 -->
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
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="195" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="196" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="197" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="198" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="199" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="217" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="218" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="219" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="220" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="221" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="222" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="223" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="224" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="225" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="226" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="227" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="228" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="229" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="230" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="231" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="232" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="233" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="234" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="235" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="236" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="237" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="238" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="239" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="240" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="241" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="242" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="243" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="244" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="245" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="246" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="247" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="248" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="249" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="250" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="251" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="252" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="269" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="270" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="271" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="272" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="273" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="274" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="275" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="276" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="277" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="278" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="279" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="280" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="281" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="282" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="283" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="284" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="285" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="286" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="287" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="288" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="289" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="290" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="291" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="292" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="293" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="294" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="295" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="296" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="297" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="298" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="299" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="309" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="310" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="311" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="312" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="313" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="314" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="315" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="316" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="317" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="318" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="319" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="329" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="330" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="331" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="332" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="333" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="334" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="335" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="336" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="337" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="338" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="339" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="341" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="343" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="345" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="347" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="348" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="349" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="350" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="351" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="352" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="353" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="354" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="355" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="356" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="357" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="358" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="359" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="360" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="361" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="362" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="363" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="364" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="365" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="366" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="367" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="368" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="369" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="370" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="371" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="372" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="373" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="374" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="375" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="376" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="377" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="378" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="379" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="380" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="381" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="382" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="383" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="384" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="385" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="386" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="387" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="388" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="389" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="390" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="391" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="392" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="393" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="394" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="395" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="396" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="397" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="398" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="399" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="400" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="401" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="402" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="403" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="404" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="405" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="406" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="407" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="408" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="409" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="410" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="411" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="412" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="413" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="414" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="415" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="416" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="417" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="418" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="419" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="420" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="421" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="422" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="423" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="424" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="425" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="426" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="427" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="428" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="429" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="430" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="431" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="432" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="433" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="434" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="435" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="436" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="437" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="438" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="439" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="440" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="441" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="442" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="443" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="444" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
      <Unknown index="445" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91"/>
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
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
