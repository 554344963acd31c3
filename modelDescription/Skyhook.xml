<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Skyhook" guid="{35e19d38-8dd1-6981-958d-ab37b6d763df}" description="Semi-active damping through the per-corner damperScale inputs: skyhook, groundhook or hybrid, continuous or on-off, from body and wheel velocities" author="Chassis.fmu project" version="0.1.0" generationTool="fmi2 crate (Rust) 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Skyhook" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true" providesDirectionalDerivative="false"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="DampingLaw" description="Semi-active damping law">
      <Enumeration>
        <Item name="skyhook" value="1" description="damper to the sky on the body velocity (skyhook.hybridShare ignored: 1)"/>
        <Item name="groundhook" value="2" description="damper to the ground on the wheel velocity (hybridShare ignored: 0)"/>
        <Item name="hybrid" value="3" description="skyhook.hybridShare x skyhook + the rest x groundhook"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DampingSwitching" description="How the damping follows the law">
      <Enumeration>
        <Item name="continuous" value="1" description="the damping the law asks for, within the scale limits"/>
        <Item name="onOff" value="2" description="the largest damping when the law asks for any, else the smallest"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and other events of the simulation"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="skyhook.enabled" valueReference="1" description="Semi-active control on (off: damperScale 1, the passive damper)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="skyhook.law" valueReference="2" description="Semi-active damping law" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="DampingLaw" start="1"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="skyhook.switching" valueReference="3" description="How the damping follows the law" causality="parameter" variability="tunable" initial="exact">
      <Enumeration declaredType="DampingSwitching" start="1"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="skyhook.cSky" valueReference="4" description="Skyhook damping coefficient (to the sky)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="5000"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="skyhook.cGround" valueReference="5" description="Groundhook damping coefficient (to the ground)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" min="0" max="10000000" start="2500"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="skyhook.hybridShare" valueReference="6" description="Hybrid law: share alpha of the skyhook term" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" max="1" start="0.5"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="skyhook.minScale" valueReference="7" description="Smallest damping, times the passive damper" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" max="100" start="0.2"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="skyhook.maxScale" valueReference="8" description="Largest damping, times the passive damper" causality="parameter" variability="tunable" initial="exact">
      <Real min="0" max="100" start="2.5"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="skyhook.rateFilter" valueReference="9" description="Time constant of the low-pass on the travel rate (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="vehicle.cgToFront" valueReference="10" description="Distance of the CG behind the front axle (a): corner positions" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0" max="20" start="1.2"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="vehicle.wheelbase" valueReference="11" description="Wheelbase L: corner positions" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20" start="2.7"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="susp.front.track" valueReference="12" description="Front track: corner positions" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="4" start="1.55"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="susp.rear.track" valueReference="13" description="Rear track: corner positions" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.3" max="4" start="1.55"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="susp.front.passiveDamping" valueReference="14" description="Passive front damper coefficient (Chassis damperScale 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1" max="10000000" start="2500"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="susp.rear.passiveDamping" valueReference="15" description="Passive rear damper coefficient (Chassis damperScale 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="1" max="10000000" start="2500"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="body.w" valueReference="20" description="Vertical velocity of the CG in body axes, positive up (Chassis body.w)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" start="0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="body.rollRate" valueReference="21" description="Roll rate p, positive right side down (Chassis body.rollRate)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="body.pitchRate" valueReference="22" description="Pitch rate q, positive nose down (Chassis body.pitchRate)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="susp.fl.travel" valueReference="30" description="Suspension travel from static, compression positive (Chassis output)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="susp.fl.damperScale" valueReference="31" description="Damper scale, 1 = passive (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="skyhook.fl.bodyVelocity" valueReference="32" description="Body vertical velocity at the corner, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="skyhook.fl.extensionRate" valueReference="33" description="Damper extension rate, -d(travel)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="susp.fr.travel" valueReference="34" description="Suspension travel from static, compression positive (Chassis output)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="susp.fr.damperScale" valueReference="35" description="Damper scale, 1 = passive (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="skyhook.fr.bodyVelocity" valueReference="36" description="Body vertical velocity at the corner, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="skyhook.fr.extensionRate" valueReference="37" description="Damper extension rate, -d(travel)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="susp.rl.travel" valueReference="38" description="Suspension travel from static, compression positive (Chassis output)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="susp.rl.damperScale" valueReference="39" description="Damper scale, 1 = passive (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="skyhook.rl.bodyVelocity" valueReference="40" description="Body vertical velocity at the corner, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="skyhook.rl.extensionRate" valueReference="41" description="Damper extension rate, -d(travel)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="susp.rr.travel" valueReference="42" description="Suspension travel from static, compression positive (Chassis output)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="susp.rr.damperScale" valueReference="43" description="Damper scale, 1 = passive (Chassis input)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="skyhook.rr.bodyVelocity" valueReference="44" description="Body vertical velocity at the corner, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="skyhook.rr.extensionRate" valueReference="45" description="Damper extension rate, -d(travel)/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
