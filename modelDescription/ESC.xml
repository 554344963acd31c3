<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ESC" guid="{488564c7-ccb1-ff27-d4bb-c615bbc40617}" description="Electronic stability control: bicycle-model yaw-rate reference bounded by mu g / u, side-slip bound, differential braking through the four wheel brake torques, engine-torque cut" author="Chassis.fmu project" version="0.1.0" generationTool="fmi2 crate (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ESC" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="mph" factor="2.2369362920544025"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
      <DisplayUnit name="g" factor="0.10197162129779283"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad.s2/m">
      <BaseUnit m="-1" s="2" rad="1"/>
      <DisplayUnit name="deg/g" factor="561.8796561619687"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and other events of the simulation"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="esc.enabled" valueReference="1" description="Stability control on (off: the requested torques pass unchanged)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="2" description="Wheelbase L of the reference model" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20" start="2.7"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="vehicle.track" valueReference="3" description="Track t: brake force to yaw moment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="4" start="1.55"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="steer.ratio" valueReference="4" description="Steering ratio, steering-wheel angle / road-wheel angle" causality="parameter" variability="fixed" initial="exact">
      <Real min="1" max="100" start="16"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="wheel.rollingRadius" valueReference="5" description="Rolling radius: brake force to brake torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="3" start="0.3"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="vehicle.gravity" valueReference="6" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0.1" max="30" start="9.81"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="esc.understeerGradient" valueReference="7" description="Understeer gradient K of the reference, delta = L/R + K a_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad.s2/m" displayUnit="deg/g" min="-0.1" max="0.1" start="0.0025"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="esc.friction" valueReference="8" description="Road friction the reference is bounded by, |r_ref| &lt;= mu g / u" causality="parameter" variability="tunable" initial="exact">
      <Real min="0.05" max="3" start="0.9"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="esc.yawRateDeadband" valueReference="9" description="Yaw-rate error the ESC lets pass" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" min="0" max="1" start="0.03490658503988659"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="esc.yawRateGain" valueReference="10" description="Yaw moment per yaw-rate error beyond the dead band" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="10000000" start="30000"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="esc.sideslipLimit" valueReference="11" description="Body slip angle beyond which the slip term acts" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1.5" start="0.06981317007977318"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="esc.sideslipGain" valueReference="12" description="Yaw moment per body slip angle beyond the limit" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" max="100000000" start="100000"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="esc.minSpeed" valueReference="13" description="Below this forward speed the ESC stays off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" displayUnit="km/h" min="0.1" max="100" start="5"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="esc.maxBrakeTorque" valueReference="14" description="Largest brake torque the ESC puts on one wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="100000" start="3000"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="esc.brakeTimeConstant" valueReference="15" description="Time constant of the brake torque build-up" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0.03"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="body.yawRate" valueReference="20" description="Yaw rate r, positive turning left (Chassis body.yawRate)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="body.u" valueReference="21" description="Forward velocity (Chassis body.u)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="body.sideslip" valueReference="22" description="Body slip angle, positive moving left of the heading (Chassis body.sideslip)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="steer.appliedSteeringWheelAngle" valueReference="23" description="Steering-wheel angle the vehicle sees, positive left (Chassis output)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="esc.yawRateReference" valueReference="50" description="Yaw-rate reference: bicycle model, bounded by mu g / u" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="esc.yawMomentDemand" valueReference="51" description="Yaw moment the ESC asks for, positive turning left" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="esc.active" valueReference="52" description="The ESC asks for a yaw moment" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="esc.engineTorqueCut" valueReference="53" description="Share of the requested drive torque cut (1 while active)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="request.fl.driveTorque" valueReference="30" description="Requested drive torque (from a driver), positive drives forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="request.fl.brakeTorque" valueReference="31" description="Requested brake torque (from a driver), &gt;= 0" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="esc.fl.brakeTorque" valueReference="32" description="Brake torque the ESC adds at this wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="wheel.fl.driveTorque" valueReference="33" description="Drive torque to the vehicle: the request less the cut (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="wheel.fl.brakeTorque" valueReference="34" description="Brake torque to the vehicle: the request plus the ESC&apos;s (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="request.fr.driveTorque" valueReference="35" description="Requested drive torque (from a driver), positive drives forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="request.fr.brakeTorque" valueReference="36" description="Requested brake torque (from a driver), &gt;= 0" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="esc.fr.brakeTorque" valueReference="37" description="Brake torque the ESC adds at this wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="wheel.fr.driveTorque" valueReference="38" description="Drive torque to the vehicle: the request less the cut (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="wheel.fr.brakeTorque" valueReference="39" description="Brake torque to the vehicle: the request plus the ESC&apos;s (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="request.rl.driveTorque" valueReference="40" description="Requested drive torque (from a driver), positive drives forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="request.rl.brakeTorque" valueReference="41" description="Requested brake torque (from a driver), &gt;= 0" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="esc.rl.brakeTorque" valueReference="42" description="Brake torque the ESC adds at this wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="wheel.rl.driveTorque" valueReference="43" description="Drive torque to the vehicle: the request less the cut (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="wheel.rl.brakeTorque" valueReference="44" description="Brake torque to the vehicle: the request plus the ESC&apos;s (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="request.rr.driveTorque" valueReference="45" description="Requested drive torque (from a driver), positive drives forward" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="request.rr.brakeTorque" valueReference="46" description="Requested brake torque (from a driver), &gt;= 0" causality="input" variability="continuous">
      <Real unit="N.m" min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="esc.rr.brakeTorque" valueReference="47" description="Brake torque the ESC adds at this wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="wheel.rr.driveTorque" valueReference="48" description="Drive torque to the vehicle: the request less the cut (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="wheel.rr.brakeTorque" valueReference="49" description="Brake torque to the vehicle: the request plus the ESC&apos;s (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
