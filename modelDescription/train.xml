<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="curvebridge_train" guid="{d053f1ef-0acb-5f29-4fd9-b0baaf40ba4a}" description="curvebridge train subsystem: multibody vehicles of a consist with wheel–rail contact on curves, driven by the rail motion, curvature and cant under each wheelset" generationTool="curvebridge-fmi2 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="train" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="km/h">
      <BaseUnit m="1" s="-1" factor="0.2777777777777778"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialisation, termination and reset"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal (always logged)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="speed_kmh" valueReference="0" description="train speed" causality="parameter" variability="fixed" initial="exact">
      <Real start="60.0" unit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="start_chainage_m" valueReference="1" description="chainage of wheelset 0 at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_from_m" valueReference="2" description="a vehicle is integrated once its leading wheelset has reached this chainage" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_to_m" valueReference="3" description="a vehicle is frozen once its trailing wheelset has passed this chainage" causality="parameter" variability="fixed" initial="exact">
      <Real start="1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_y" valueReference="4" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_z" valueReference="5" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_roll" valueReference="6" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vy" valueReference="7" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vz" valueReference="8" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vroll" valueReference="9" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].curvature" valueReference="10" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].cant" valueReference="11" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_y" valueReference="12" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_z" valueReference="13" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_roll" valueReference="14" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vy" valueReference="15" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vz" valueReference="16" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vroll" valueReference="17" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].curvature" valueReference="18" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].cant" valueReference="19" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_y" valueReference="20" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_z" valueReference="21" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_roll" valueReference="22" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vy" valueReference="23" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vz" valueReference="24" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vroll" valueReference="25" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].curvature" valueReference="26" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].cant" valueReference="27" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_y" valueReference="28" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_z" valueReference="29" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_roll" valueReference="30" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vy" valueReference="31" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vz" valueReference="32" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vroll" valueReference="33" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].curvature" valueReference="34" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].cant" valueReference="35" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_y" valueReference="36" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_z" valueReference="37" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_roll" valueReference="38" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vy" valueReference="39" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vz" valueReference="40" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vroll" valueReference="41" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].curvature" valueReference="42" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].cant" valueReference="43" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_y" valueReference="44" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_z" valueReference="45" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_roll" valueReference="46" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vy" valueReference="47" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vz" valueReference="48" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vroll" valueReference="49" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].curvature" valueReference="50" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].cant" valueReference="51" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_y" valueReference="52" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_z" valueReference="53" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_roll" valueReference="54" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vy" valueReference="55" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vz" valueReference="56" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vroll" valueReference="57" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].curvature" valueReference="58" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].cant" valueReference="59" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_y" valueReference="60" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_z" valueReference="61" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_roll" valueReference="62" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vy" valueReference="63" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vz" valueReference="64" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vroll" valueReference="65" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].curvature" valueReference="66" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].cant" valueReference="67" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_y" valueReference="68" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_z" valueReference="69" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_roll" valueReference="70" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vy" valueReference="71" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vz" valueReference="72" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vroll" valueReference="73" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].curvature" valueReference="74" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].cant" valueReference="75" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_y" valueReference="76" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_z" valueReference="77" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_roll" valueReference="78" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vy" valueReference="79" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vz" valueReference="80" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vroll" valueReference="81" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].curvature" valueReference="82" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].cant" valueReference="83" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_y" valueReference="84" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_z" valueReference="85" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_roll" valueReference="86" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vy" valueReference="87" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vz" valueReference="88" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vroll" valueReference="89" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].curvature" valueReference="90" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].cant" valueReference="91" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_y" valueReference="92" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_z" valueReference="93" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_roll" valueReference="94" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vy" valueReference="95" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vz" valueReference="96" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vroll" valueReference="97" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].curvature" valueReference="98" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].cant" valueReference="99" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_y" valueReference="100" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_z" valueReference="101" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_roll" valueReference="102" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vy" valueReference="103" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vz" valueReference="104" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vroll" valueReference="105" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].curvature" valueReference="106" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].cant" valueReference="107" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_y" valueReference="108" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_z" valueReference="109" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_roll" valueReference="110" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vy" valueReference="111" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vz" valueReference="112" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vroll" valueReference="113" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].curvature" valueReference="114" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].cant" valueReference="115" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_y" valueReference="116" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_z" valueReference="117" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_roll" valueReference="118" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vy" valueReference="119" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vz" valueReference="120" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vroll" valueReference="121" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].curvature" valueReference="122" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].cant" valueReference="123" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_y" valueReference="124" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_z" valueReference="125" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_roll" valueReference="126" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vy" valueReference="127" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vz" valueReference="128" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vroll" valueReference="129" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].curvature" valueReference="130" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].cant" valueReference="131" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_y" valueReference="132" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_z" valueReference="133" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_roll" valueReference="134" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vy" valueReference="135" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vz" valueReference="136" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vroll" valueReference="137" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].curvature" valueReference="138" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].cant" valueReference="139" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_y" valueReference="140" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_z" valueReference="141" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_roll" valueReference="142" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vy" valueReference="143" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vz" valueReference="144" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vroll" valueReference="145" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].curvature" valueReference="146" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].cant" valueReference="147" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_y" valueReference="148" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_z" valueReference="149" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_roll" valueReference="150" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vy" valueReference="151" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vz" valueReference="152" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vroll" valueReference="153" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].curvature" valueReference="154" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].cant" valueReference="155" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_y" valueReference="156" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_z" valueReference="157" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_roll" valueReference="158" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vy" valueReference="159" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vz" valueReference="160" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vroll" valueReference="161" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].curvature" valueReference="162" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].cant" valueReference="163" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_y" valueReference="164" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_z" valueReference="165" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_roll" valueReference="166" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vy" valueReference="167" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vz" valueReference="168" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vroll" valueReference="169" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].curvature" valueReference="170" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].cant" valueReference="171" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_y" valueReference="172" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_z" valueReference="173" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_roll" valueReference="174" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vy" valueReference="175" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vz" valueReference="176" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vroll" valueReference="177" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].curvature" valueReference="178" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].cant" valueReference="179" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_y" valueReference="180" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_z" valueReference="181" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_roll" valueReference="182" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vy" valueReference="183" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vz" valueReference="184" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vroll" valueReference="185" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].curvature" valueReference="186" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].cant" valueReference="187" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_y" valueReference="188" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_z" valueReference="189" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_roll" valueReference="190" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vy" valueReference="191" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vz" valueReference="192" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vroll" valueReference="193" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].curvature" valueReference="194" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].cant" valueReference="195" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_y" valueReference="196" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_z" valueReference="197" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_roll" valueReference="198" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vy" valueReference="199" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vz" valueReference="200" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vroll" valueReference="201" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].curvature" valueReference="202" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].cant" valueReference="203" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_y" valueReference="204" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_z" valueReference="205" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_roll" valueReference="206" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vy" valueReference="207" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vz" valueReference="208" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vroll" valueReference="209" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].curvature" valueReference="210" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].cant" valueReference="211" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_y" valueReference="212" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_z" valueReference="213" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_roll" valueReference="214" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vy" valueReference="215" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vz" valueReference="216" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vroll" valueReference="217" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].curvature" valueReference="218" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].cant" valueReference="219" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_y" valueReference="220" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_z" valueReference="221" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_roll" valueReference="222" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vy" valueReference="223" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vz" valueReference="224" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vroll" valueReference="225" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].curvature" valueReference="226" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].cant" valueReference="227" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_y" valueReference="228" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_z" valueReference="229" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_roll" valueReference="230" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vy" valueReference="231" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vz" valueReference="232" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vroll" valueReference="233" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].curvature" valueReference="234" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].cant" valueReference="235" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_y" valueReference="236" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_z" valueReference="237" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_roll" valueReference="238" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vy" valueReference="239" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vz" valueReference="240" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vroll" valueReference="241" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].curvature" valueReference="242" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].cant" valueReference="243" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_y" valueReference="244" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_z" valueReference="245" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_roll" valueReference="246" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vy" valueReference="247" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vz" valueReference="248" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vroll" valueReference="249" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].curvature" valueReference="250" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].cant" valueReference="251" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_y" valueReference="252" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_z" valueReference="253" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_roll" valueReference="254" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vy" valueReference="255" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vz" valueReference="256" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vroll" valueReference="257" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].curvature" valueReference="258" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].cant" valueReference="259" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_y" valueReference="260" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_z" valueReference="261" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_roll" valueReference="262" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vy" valueReference="263" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vz" valueReference="264" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vroll" valueReference="265" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].curvature" valueReference="266" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].cant" valueReference="267" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_y" valueReference="268" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_z" valueReference="269" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_roll" valueReference="270" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vy" valueReference="271" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vz" valueReference="272" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vroll" valueReference="273" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].curvature" valueReference="274" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].cant" valueReference="275" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_y" valueReference="276" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_z" valueReference="277" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_roll" valueReference="278" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vy" valueReference="279" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vz" valueReference="280" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vroll" valueReference="281" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].curvature" valueReference="282" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].cant" valueReference="283" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_y" valueReference="284" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_z" valueReference="285" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_roll" valueReference="286" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vy" valueReference="287" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vz" valueReference="288" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vroll" valueReference="289" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].curvature" valueReference="290" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].cant" valueReference="291" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_y" valueReference="292" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_z" valueReference="293" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_roll" valueReference="294" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vy" valueReference="295" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vz" valueReference="296" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vroll" valueReference="297" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].curvature" valueReference="298" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].cant" valueReference="299" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_y" valueReference="300" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_z" valueReference="301" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_roll" valueReference="302" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vy" valueReference="303" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vz" valueReference="304" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vroll" valueReference="305" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].curvature" valueReference="306" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].cant" valueReference="307" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_y" valueReference="308" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_z" valueReference="309" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_roll" valueReference="310" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vy" valueReference="311" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vz" valueReference="312" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vroll" valueReference="313" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].curvature" valueReference="314" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].cant" valueReference="315" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_y" valueReference="316" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_z" valueReference="317" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_roll" valueReference="318" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vy" valueReference="319" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vz" valueReference="320" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vroll" valueReference="321" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].curvature" valueReference="322" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].cant" valueReference="323" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_y" valueReference="324" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_z" valueReference="325" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_roll" valueReference="326" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vy" valueReference="327" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vz" valueReference="328" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vroll" valueReference="329" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].curvature" valueReference="330" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].cant" valueReference="331" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_y" valueReference="332" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_z" valueReference="333" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_roll" valueReference="334" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vy" valueReference="335" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vz" valueReference="336" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vroll" valueReference="337" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].curvature" valueReference="338" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].cant" valueReference="339" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_y" valueReference="340" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_z" valueReference="341" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_roll" valueReference="342" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vy" valueReference="343" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vz" valueReference="344" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vroll" valueReference="345" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].curvature" valueReference="346" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].cant" valueReference="347" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_y" valueReference="348" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_z" valueReference="349" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_roll" valueReference="350" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vy" valueReference="351" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vz" valueReference="352" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vroll" valueReference="353" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].curvature" valueReference="354" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].cant" valueReference="355" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_y" valueReference="356" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_z" valueReference="357" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_roll" valueReference="358" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vy" valueReference="359" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vz" valueReference="360" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vroll" valueReference="361" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].curvature" valueReference="362" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].cant" valueReference="363" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_y" valueReference="364" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_z" valueReference="365" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_roll" valueReference="366" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vy" valueReference="367" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vz" valueReference="368" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vroll" valueReference="369" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].curvature" valueReference="370" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].cant" valueReference="371" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_y" valueReference="372" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_z" valueReference="373" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_roll" valueReference="374" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vy" valueReference="375" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vz" valueReference="376" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vroll" valueReference="377" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].curvature" valueReference="378" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].cant" valueReference="379" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_y" valueReference="380" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_z" valueReference="381" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_roll" valueReference="382" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vy" valueReference="383" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vz" valueReference="384" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vroll" valueReference="385" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].curvature" valueReference="386" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].cant" valueReference="387" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_y" valueReference="388" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_z" valueReference="389" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_roll" valueReference="390" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vy" valueReference="391" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vz" valueReference="392" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vroll" valueReference="393" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].curvature" valueReference="394" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].cant" valueReference="395" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_y" valueReference="396" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_z" valueReference="397" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_roll" valueReference="398" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vy" valueReference="399" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vz" valueReference="400" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vroll" valueReference="401" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].curvature" valueReference="402" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].cant" valueReference="403" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_y" valueReference="404" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_z" valueReference="405" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_roll" valueReference="406" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vy" valueReference="407" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vz" valueReference="408" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vroll" valueReference="409" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].curvature" valueReference="410" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].cant" valueReference="411" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_y" valueReference="412" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_z" valueReference="413" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_roll" valueReference="414" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vy" valueReference="415" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vz" valueReference="416" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vroll" valueReference="417" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].curvature" valueReference="418" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].cant" valueReference="419" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_y" valueReference="420" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_z" valueReference="421" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_roll" valueReference="422" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vy" valueReference="423" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vz" valueReference="424" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vroll" valueReference="425" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].curvature" valueReference="426" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].cant" valueReference="427" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_y" valueReference="428" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_z" valueReference="429" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_roll" valueReference="430" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vy" valueReference="431" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vz" valueReference="432" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vroll" valueReference="433" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].curvature" valueReference="434" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].cant" valueReference="435" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_y" valueReference="436" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_z" valueReference="437" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_roll" valueReference="438" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vy" valueReference="439" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vz" valueReference="440" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vroll" valueReference="441" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].curvature" valueReference="442" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].cant" valueReference="443" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_y" valueReference="444" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_z" valueReference="445" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_roll" valueReference="446" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vy" valueReference="447" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vz" valueReference="448" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vroll" valueReference="449" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].curvature" valueReference="450" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].cant" valueReference="451" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_y" valueReference="452" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_z" valueReference="453" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_roll" valueReference="454" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vy" valueReference="455" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vz" valueReference="456" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vroll" valueReference="457" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].curvature" valueReference="458" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].cant" valueReference="459" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_y" valueReference="460" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_z" valueReference="461" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_roll" valueReference="462" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vy" valueReference="463" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vz" valueReference="464" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vroll" valueReference="465" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].curvature" valueReference="466" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].cant" valueReference="467" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_y" valueReference="468" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_z" valueReference="469" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_roll" valueReference="470" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vy" valueReference="471" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vz" valueReference="472" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vroll" valueReference="473" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].curvature" valueReference="474" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].cant" valueReference="475" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_y" valueReference="476" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_z" valueReference="477" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_roll" valueReference="478" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vy" valueReference="479" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vz" valueReference="480" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vroll" valueReference="481" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].curvature" valueReference="482" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].cant" valueReference="483" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_y" valueReference="484" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_z" valueReference="485" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_roll" valueReference="486" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vy" valueReference="487" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vz" valueReference="488" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vroll" valueReference="489" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].curvature" valueReference="490" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].cant" valueReference="491" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_y" valueReference="492" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_z" valueReference="493" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_roll" valueReference="494" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vy" valueReference="495" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vz" valueReference="496" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vroll" valueReference="497" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].curvature" valueReference="498" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].cant" valueReference="499" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_y" valueReference="500" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_z" valueReference="501" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_roll" valueReference="502" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vy" valueReference="503" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vz" valueReference="504" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vroll" valueReference="505" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].curvature" valueReference="506" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].cant" valueReference="507" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_y" valueReference="508" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_z" valueReference="509" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_roll" valueReference="510" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vy" valueReference="511" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vz" valueReference="512" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vroll" valueReference="513" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].curvature" valueReference="514" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].cant" valueReference="515" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_y" valueReference="516" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_z" valueReference="517" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_roll" valueReference="518" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vy" valueReference="519" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vz" valueReference="520" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vroll" valueReference="521" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].curvature" valueReference="522" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].cant" valueReference="523" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_y" valueReference="524" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_z" valueReference="525" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_roll" valueReference="526" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vy" valueReference="527" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vz" valueReference="528" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vroll" valueReference="529" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].curvature" valueReference="530" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].cant" valueReference="531" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_y" valueReference="532" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_z" valueReference="533" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_roll" valueReference="534" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vy" valueReference="535" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vz" valueReference="536" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vroll" valueReference="537" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].curvature" valueReference="538" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].cant" valueReference="539" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_y" valueReference="540" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_z" valueReference="541" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_roll" valueReference="542" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vy" valueReference="543" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vz" valueReference="544" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vroll" valueReference="545" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].curvature" valueReference="546" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].cant" valueReference="547" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_y" valueReference="548" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_z" valueReference="549" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_roll" valueReference="550" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vy" valueReference="551" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vz" valueReference="552" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vroll" valueReference="553" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].curvature" valueReference="554" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].cant" valueReference="555" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_y" valueReference="556" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_z" valueReference="557" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_roll" valueReference="558" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vy" valueReference="559" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vz" valueReference="560" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vroll" valueReference="561" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].curvature" valueReference="562" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].cant" valueReference="563" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_y" valueReference="564" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_z" valueReference="565" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_roll" valueReference="566" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vy" valueReference="567" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vz" valueReference="568" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vroll" valueReference="569" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].curvature" valueReference="570" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].cant" valueReference="571" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_y" valueReference="572" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_z" valueReference="573" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_roll" valueReference="574" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vy" valueReference="575" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vz" valueReference="576" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vroll" valueReference="577" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].curvature" valueReference="578" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].cant" valueReference="579" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_y" valueReference="580" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_z" valueReference="581" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_roll" valueReference="582" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vy" valueReference="583" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vz" valueReference="584" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vroll" valueReference="585" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].curvature" valueReference="586" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].cant" valueReference="587" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_y" valueReference="588" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_z" valueReference="589" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_roll" valueReference="590" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vy" valueReference="591" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vz" valueReference="592" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vroll" valueReference="593" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].curvature" valueReference="594" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].cant" valueReference="595" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_y" valueReference="596" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_z" valueReference="597" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_roll" valueReference="598" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vy" valueReference="599" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vz" valueReference="600" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vroll" valueReference="601" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].curvature" valueReference="602" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].cant" valueReference="603" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_y" valueReference="604" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_z" valueReference="605" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_roll" valueReference="606" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vy" valueReference="607" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vz" valueReference="608" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vroll" valueReference="609" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].curvature" valueReference="610" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].cant" valueReference="611" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_y" valueReference="612" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_z" valueReference="613" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_roll" valueReference="614" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vy" valueReference="615" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vz" valueReference="616" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vroll" valueReference="617" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].curvature" valueReference="618" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].cant" valueReference="619" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_y" valueReference="620" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_z" valueReference="621" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_roll" valueReference="622" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vy" valueReference="623" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vz" valueReference="624" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vroll" valueReference="625" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].curvature" valueReference="626" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].cant" valueReference="627" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_y" valueReference="628" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_z" valueReference="629" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_roll" valueReference="630" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vy" valueReference="631" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vz" valueReference="632" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vroll" valueReference="633" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].curvature" valueReference="634" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].cant" valueReference="635" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_y" valueReference="636" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_z" valueReference="637" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_roll" valueReference="638" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vy" valueReference="639" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vz" valueReference="640" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vroll" valueReference="641" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].curvature" valueReference="642" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].cant" valueReference="643" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_y" valueReference="644" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_z" valueReference="645" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_roll" valueReference="646" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vy" valueReference="647" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vz" valueReference="648" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vroll" valueReference="649" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].curvature" valueReference="650" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].cant" valueReference="651" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_y" valueReference="652" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_z" valueReference="653" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_roll" valueReference="654" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vy" valueReference="655" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vz" valueReference="656" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vroll" valueReference="657" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].curvature" valueReference="658" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].cant" valueReference="659" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_y" valueReference="660" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_z" valueReference="661" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_roll" valueReference="662" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vy" valueReference="663" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vz" valueReference="664" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vroll" valueReference="665" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].curvature" valueReference="666" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].cant" valueReference="667" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_y" valueReference="668" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_z" valueReference="669" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_roll" valueReference="670" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vy" valueReference="671" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vz" valueReference="672" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vroll" valueReference="673" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].curvature" valueReference="674" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].cant" valueReference="675" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_y" valueReference="676" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_z" valueReference="677" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_roll" valueReference="678" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vy" valueReference="679" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vz" valueReference="680" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vroll" valueReference="681" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].curvature" valueReference="682" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].cant" valueReference="683" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_y" valueReference="684" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_z" valueReference="685" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_roll" valueReference="686" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vy" valueReference="687" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vz" valueReference="688" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vroll" valueReference="689" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].curvature" valueReference="690" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].cant" valueReference="691" description="rail under the wheelset / track geometry" causality="input" variability="continuous">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].s" valueReference="692" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Fy" valueReference="693" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Fz" valueReference="694" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Mx" valueReference="695" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].reads_rails" valueReference="696" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].s" valueReference="697" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Fy" valueReference="698" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Fz" valueReference="699" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Mx" valueReference="700" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].reads_rails" valueReference="701" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].s" valueReference="702" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Fy" valueReference="703" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Fz" valueReference="704" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Mx" valueReference="705" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].reads_rails" valueReference="706" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].s" valueReference="707" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Fy" valueReference="708" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Fz" valueReference="709" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Mx" valueReference="710" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].reads_rails" valueReference="711" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].s" valueReference="712" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Fy" valueReference="713" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Fz" valueReference="714" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Mx" valueReference="715" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].reads_rails" valueReference="716" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].s" valueReference="717" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Fy" valueReference="718" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Fz" valueReference="719" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="225630.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Mx" valueReference="720" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="169222.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].reads_rails" valueReference="721" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].s" valueReference="722" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Fy" valueReference="723" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Fz" valueReference="724" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Mx" valueReference="725" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].reads_rails" valueReference="726" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].s" valueReference="727" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Fy" valueReference="728" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Fz" valueReference="729" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Mx" valueReference="730" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].reads_rails" valueReference="731" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].s" valueReference="732" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Fy" valueReference="733" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Fz" valueReference="734" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Mx" valueReference="735" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].reads_rails" valueReference="736" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].s" valueReference="737" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Fy" valueReference="738" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Fz" valueReference="739" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Mx" valueReference="740" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].reads_rails" valueReference="741" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].s" valueReference="742" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Fy" valueReference="743" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Fz" valueReference="744" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Mx" valueReference="745" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].reads_rails" valueReference="746" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].s" valueReference="747" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Fy" valueReference="748" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Fz" valueReference="749" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Mx" valueReference="750" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].reads_rails" valueReference="751" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].s" valueReference="752" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Fy" valueReference="753" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Fz" valueReference="754" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Mx" valueReference="755" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].reads_rails" valueReference="756" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].s" valueReference="757" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Fy" valueReference="758" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Fz" valueReference="759" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Mx" valueReference="760" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].reads_rails" valueReference="761" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].s" valueReference="762" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Fy" valueReference="763" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Fz" valueReference="764" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Mx" valueReference="765" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].reads_rails" valueReference="766" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].s" valueReference="767" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Fy" valueReference="768" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Fz" valueReference="769" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Mx" valueReference="770" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].reads_rails" valueReference="771" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].s" valueReference="772" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Fy" valueReference="773" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Fz" valueReference="774" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Mx" valueReference="775" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].reads_rails" valueReference="776" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].s" valueReference="777" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Fy" valueReference="778" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Fz" valueReference="779" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Mx" valueReference="780" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].reads_rails" valueReference="781" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].s" valueReference="782" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Fy" valueReference="783" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Fz" valueReference="784" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Mx" valueReference="785" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].reads_rails" valueReference="786" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].s" valueReference="787" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Fy" valueReference="788" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Fz" valueReference="789" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Mx" valueReference="790" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].reads_rails" valueReference="791" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].s" valueReference="792" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Fy" valueReference="793" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Fz" valueReference="794" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Mx" valueReference="795" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].reads_rails" valueReference="796" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].s" valueReference="797" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Fy" valueReference="798" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Fz" valueReference="799" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Mx" valueReference="800" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].reads_rails" valueReference="801" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].s" valueReference="802" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Fy" valueReference="803" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Fz" valueReference="804" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Mx" valueReference="805" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].reads_rails" valueReference="806" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].s" valueReference="807" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Fy" valueReference="808" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Fz" valueReference="809" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Mx" valueReference="810" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].reads_rails" valueReference="811" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].s" valueReference="812" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Fy" valueReference="813" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Fz" valueReference="814" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Mx" valueReference="815" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].reads_rails" valueReference="816" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].s" valueReference="817" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Fy" valueReference="818" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Fz" valueReference="819" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Mx" valueReference="820" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].reads_rails" valueReference="821" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].s" valueReference="822" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Fy" valueReference="823" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Fz" valueReference="824" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Mx" valueReference="825" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].reads_rails" valueReference="826" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].s" valueReference="827" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Fy" valueReference="828" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Fz" valueReference="829" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Mx" valueReference="830" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].reads_rails" valueReference="831" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].s" valueReference="832" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Fy" valueReference="833" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Fz" valueReference="834" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Mx" valueReference="835" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].reads_rails" valueReference="836" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].s" valueReference="837" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Fy" valueReference="838" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Fz" valueReference="839" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Mx" valueReference="840" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].reads_rails" valueReference="841" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].s" valueReference="842" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Fy" valueReference="843" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Fz" valueReference="844" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Mx" valueReference="845" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].reads_rails" valueReference="846" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].s" valueReference="847" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Fy" valueReference="848" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Fz" valueReference="849" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Mx" valueReference="850" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].reads_rails" valueReference="851" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].s" valueReference="852" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Fy" valueReference="853" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Fz" valueReference="854" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Mx" valueReference="855" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].reads_rails" valueReference="856" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].s" valueReference="857" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Fy" valueReference="858" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Fz" valueReference="859" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Mx" valueReference="860" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].reads_rails" valueReference="861" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].s" valueReference="862" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Fy" valueReference="863" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Fz" valueReference="864" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Mx" valueReference="865" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].reads_rails" valueReference="866" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].s" valueReference="867" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Fy" valueReference="868" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Fz" valueReference="869" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Mx" valueReference="870" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].reads_rails" valueReference="871" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].s" valueReference="872" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Fy" valueReference="873" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Fz" valueReference="874" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Mx" valueReference="875" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].reads_rails" valueReference="876" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].s" valueReference="877" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Fy" valueReference="878" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Fz" valueReference="879" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Mx" valueReference="880" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].reads_rails" valueReference="881" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].s" valueReference="882" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Fy" valueReference="883" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Fz" valueReference="884" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Mx" valueReference="885" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].reads_rails" valueReference="886" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].s" valueReference="887" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Fy" valueReference="888" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Fz" valueReference="889" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Mx" valueReference="890" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].reads_rails" valueReference="891" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].s" valueReference="892" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Fy" valueReference="893" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Fz" valueReference="894" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Mx" valueReference="895" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].reads_rails" valueReference="896" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].s" valueReference="897" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Fy" valueReference="898" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Fz" valueReference="899" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Mx" valueReference="900" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].reads_rails" valueReference="901" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].s" valueReference="902" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Fy" valueReference="903" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Fz" valueReference="904" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Mx" valueReference="905" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].reads_rails" valueReference="906" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].s" valueReference="907" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Fy" valueReference="908" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Fz" valueReference="909" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Mx" valueReference="910" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].reads_rails" valueReference="911" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].s" valueReference="912" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Fy" valueReference="913" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Fz" valueReference="914" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Mx" valueReference="915" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].reads_rails" valueReference="916" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].s" valueReference="917" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Fy" valueReference="918" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Fz" valueReference="919" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="201840.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Mx" valueReference="920" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="151380.5625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].reads_rails" valueReference="921" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].s" valueReference="922" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Fy" valueReference="923" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Fz" valueReference="924" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Mx" valueReference="925" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].reads_rails" valueReference="926" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].s" valueReference="927" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Fy" valueReference="928" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Fz" valueReference="929" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Mx" valueReference="930" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].reads_rails" valueReference="931" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].s" valueReference="932" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Fy" valueReference="933" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Fz" valueReference="934" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Mx" valueReference="935" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].reads_rails" valueReference="936" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].s" valueReference="937" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Fy" valueReference="938" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Fz" valueReference="939" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Mx" valueReference="940" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].reads_rails" valueReference="941" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].s" valueReference="942" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Fy" valueReference="943" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Fz" valueReference="944" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Mx" valueReference="945" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].reads_rails" valueReference="946" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].s" valueReference="947" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Fy" valueReference="948" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Fz" valueReference="949" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Mx" valueReference="950" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].reads_rails" valueReference="951" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].s" valueReference="952" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Fy" valueReference="953" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Fz" valueReference="954" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Mx" valueReference="955" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].reads_rails" valueReference="956" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].s" valueReference="957" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Fy" valueReference="958" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Fz" valueReference="959" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Mx" valueReference="960" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].reads_rails" valueReference="961" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].s" valueReference="962" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Fy" valueReference="963" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Fz" valueReference="964" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Mx" valueReference="965" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].reads_rails" valueReference="966" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].s" valueReference="967" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Fy" valueReference="968" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Fz" valueReference="969" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Mx" valueReference="970" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].reads_rails" valueReference="971" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].s" valueReference="972" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Fy" valueReference="973" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Fz" valueReference="974" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Mx" valueReference="975" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].reads_rails" valueReference="976" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].s" valueReference="977" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Fy" valueReference="978" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Fz" valueReference="979" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Mx" valueReference="980" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].reads_rails" valueReference="981" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].s" valueReference="982" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Fy" valueReference="983" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Fz" valueReference="984" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Mx" valueReference="985" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].reads_rails" valueReference="986" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].s" valueReference="987" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Fy" valueReference="988" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Fz" valueReference="989" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Mx" valueReference="990" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].reads_rails" valueReference="991" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].s" valueReference="992" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Fy" valueReference="993" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Fz" valueReference="994" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Mx" valueReference="995" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].reads_rails" valueReference="996" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].s" valueReference="997" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Fy" valueReference="998" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Fz" valueReference="999" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Mx" valueReference="1000" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].reads_rails" valueReference="1001" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].s" valueReference="1002" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Fy" valueReference="1003" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Fz" valueReference="1004" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Mx" valueReference="1005" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].reads_rails" valueReference="1006" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].s" valueReference="1007" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Fy" valueReference="1008" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Fz" valueReference="1009" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Mx" valueReference="1010" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].reads_rails" valueReference="1011" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].s" valueReference="1012" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Fy" valueReference="1013" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Fz" valueReference="1014" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Mx" valueReference="1015" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].reads_rails" valueReference="1016" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].s" valueReference="1017" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Fy" valueReference="1018" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Fz" valueReference="1019" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Mx" valueReference="1020" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].reads_rails" valueReference="1021" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].s" valueReference="1022" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Fy" valueReference="1023" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Fz" valueReference="1024" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Mx" valueReference="1025" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].reads_rails" valueReference="1026" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].s" valueReference="1027" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Fy" valueReference="1028" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Fz" valueReference="1029" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Mx" valueReference="1030" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].reads_rails" valueReference="1031" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].s" valueReference="1032" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Fy" valueReference="1033" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Fz" valueReference="1034" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Mx" valueReference="1035" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].reads_rails" valueReference="1036" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].s" valueReference="1037" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Fy" valueReference="1038" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Fz" valueReference="1039" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Mx" valueReference="1040" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].reads_rails" valueReference="1041" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].s" valueReference="1042" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Fy" valueReference="1043" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Fz" valueReference="1044" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Mx" valueReference="1045" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].reads_rails" valueReference="1046" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].s" valueReference="1047" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Fy" valueReference="1048" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Fz" valueReference="1049" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Mx" valueReference="1050" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].reads_rails" valueReference="1051" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].s" valueReference="1052" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Fy" valueReference="1053" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Fz" valueReference="1054" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Mx" valueReference="1055" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].reads_rails" valueReference="1056" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].s" valueReference="1057" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Fy" valueReference="1058" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Fz" valueReference="1059" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Mx" valueReference="1060" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].reads_rails" valueReference="1061" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].s" valueReference="1062" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Fy" valueReference="1063" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Fz" valueReference="1064" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Mx" valueReference="1065" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].reads_rails" valueReference="1066" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].s" valueReference="1067" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Fy" valueReference="1068" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Fz" valueReference="1069" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Mx" valueReference="1070" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].reads_rails" valueReference="1071" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].s" valueReference="1072" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Fy" valueReference="1073" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Fz" valueReference="1074" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Mx" valueReference="1075" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].reads_rails" valueReference="1076" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].s" valueReference="1077" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Fy" valueReference="1078" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Fz" valueReference="1079" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Mx" valueReference="1080" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].reads_rails" valueReference="1081" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].s" valueReference="1082" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Fy" valueReference="1083" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Fz" valueReference="1084" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Mx" valueReference="1085" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].reads_rails" valueReference="1086" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].s" valueReference="1087" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Fy" valueReference="1088" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Fz" valueReference="1089" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Mx" valueReference="1090" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].reads_rails" valueReference="1091" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].s" valueReference="1092" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Fy" valueReference="1093" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Fz" valueReference="1094" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Mx" valueReference="1095" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].reads_rails" valueReference="1096" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].s" valueReference="1097" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Fy" valueReference="1098" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Fz" valueReference="1099" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Mx" valueReference="1100" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].reads_rails" valueReference="1101" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].s" valueReference="1102" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Fy" valueReference="1103" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Fz" valueReference="1104" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Mx" valueReference="1105" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].reads_rails" valueReference="1106" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].s" valueReference="1107" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Fy" valueReference="1108" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Fz" valueReference="1109" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Mx" valueReference="1110" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].reads_rails" valueReference="1111" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].s" valueReference="1112" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Fy" valueReference="1113" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Fz" valueReference="1114" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Mx" valueReference="1115" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].reads_rails" valueReference="1116" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].s" valueReference="1117" description="chainage of the wheelset" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Fy" valueReference="1118" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Fz" valueReference="1119" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="54690.75"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Mx" valueReference="1120" description="load of the wheelset on the rails, moving track frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="41018.0625"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].reads_rails" valueReference="1121" description="1 when the train reads this wheelset&apos;s rail inputs in the coming step, else 0 (its vehicle waits before the dynamic window or is done with it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="train.derailment_coefficient_peak" valueReference="1122" description="running maximum over the train" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="train.wheel_unloading_peak" valueReference="1123" description="running maximum over the train" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="train.wheelset_lateral_force_peak" valueReference="1124" description="running maximum over the train" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="train.carbody_lateral_acc_peak" valueReference="1125" description="running maximum over the train" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="train.carbody_vertical_acc_peak" valueReference="1126" description="running maximum over the train" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="approach_shared_to_m" valueReference="1127" description="rails before this chainage are rigid track, the same under every wheelset: a vehicle equal to one ahead of it starts its integration here from that one&apos;s recorded state instead of running the approach itself" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step_s" valueReference="1128" description="step the vehicles are integrated at: a longer communication step is taken as several internal steps, the rail inputs extrapolated by the derivatives the master set (else held); a step that is no multiple of it as equal shorter ones" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.001" unit="s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
      <Unknown index="870" dependencies=""/>
      <Unknown index="871" dependencies=""/>
      <Unknown index="872" dependencies=""/>
      <Unknown index="873" dependencies=""/>
      <Unknown index="874" dependencies=""/>
      <Unknown index="875" dependencies=""/>
      <Unknown index="876" dependencies=""/>
      <Unknown index="877" dependencies=""/>
      <Unknown index="878" dependencies=""/>
      <Unknown index="879" dependencies=""/>
      <Unknown index="880" dependencies=""/>
      <Unknown index="881" dependencies=""/>
      <Unknown index="882" dependencies=""/>
      <Unknown index="883" dependencies=""/>
      <Unknown index="884" dependencies=""/>
      <Unknown index="885" dependencies=""/>
      <Unknown index="886" dependencies=""/>
      <Unknown index="887" dependencies=""/>
      <Unknown index="888" dependencies=""/>
      <Unknown index="889" dependencies=""/>
      <Unknown index="890" dependencies=""/>
      <Unknown index="891" dependencies=""/>
      <Unknown index="892" dependencies=""/>
      <Unknown index="893" dependencies=""/>
      <Unknown index="894" dependencies=""/>
      <Unknown index="895" dependencies=""/>
      <Unknown index="896" dependencies=""/>
      <Unknown index="897" dependencies=""/>
      <Unknown index="898" dependencies=""/>
      <Unknown index="899" dependencies=""/>
      <Unknown index="900" dependencies=""/>
      <Unknown index="901" dependencies=""/>
      <Unknown index="902" dependencies=""/>
      <Unknown index="903" dependencies=""/>
      <Unknown index="904" dependencies=""/>
      <Unknown index="905" dependencies=""/>
      <Unknown index="906" dependencies=""/>
      <Unknown index="907" dependencies=""/>
      <Unknown index="908" dependencies=""/>
      <Unknown index="909" dependencies=""/>
      <Unknown index="910" dependencies=""/>
      <Unknown index="911" dependencies=""/>
      <Unknown index="912" dependencies=""/>
      <Unknown index="913" dependencies=""/>
      <Unknown index="914" dependencies=""/>
      <Unknown index="915" dependencies=""/>
      <Unknown index="916" dependencies=""/>
      <Unknown index="917" dependencies=""/>
      <Unknown index="918" dependencies=""/>
      <Unknown index="919" dependencies=""/>
      <Unknown index="920" dependencies=""/>
      <Unknown index="921" dependencies=""/>
      <Unknown index="922" dependencies=""/>
      <Unknown index="923" dependencies=""/>
      <Unknown index="924" dependencies=""/>
      <Unknown index="925" dependencies=""/>
      <Unknown index="926" dependencies=""/>
      <Unknown index="927" dependencies=""/>
      <Unknown index="928" dependencies=""/>
      <Unknown index="929" dependencies=""/>
      <Unknown index="930" dependencies=""/>
      <Unknown index="931" dependencies=""/>
      <Unknown index="932" dependencies=""/>
      <Unknown index="933" dependencies=""/>
      <Unknown index="934" dependencies=""/>
      <Unknown index="935" dependencies=""/>
      <Unknown index="936" dependencies=""/>
      <Unknown index="937" dependencies=""/>
      <Unknown index="938" dependencies=""/>
      <Unknown index="939" dependencies=""/>
      <Unknown index="940" dependencies=""/>
      <Unknown index="941" dependencies=""/>
      <Unknown index="942" dependencies=""/>
      <Unknown index="943" dependencies=""/>
      <Unknown index="944" dependencies=""/>
      <Unknown index="945" dependencies=""/>
      <Unknown index="946" dependencies=""/>
      <Unknown index="947" dependencies=""/>
      <Unknown index="948" dependencies=""/>
      <Unknown index="949" dependencies=""/>
      <Unknown index="950" dependencies=""/>
      <Unknown index="951" dependencies=""/>
      <Unknown index="952" dependencies=""/>
      <Unknown index="953" dependencies=""/>
      <Unknown index="954" dependencies=""/>
      <Unknown index="955" dependencies=""/>
      <Unknown index="956" dependencies=""/>
      <Unknown index="957" dependencies=""/>
      <Unknown index="958" dependencies=""/>
      <Unknown index="959" dependencies=""/>
      <Unknown index="960" dependencies=""/>
      <Unknown index="961" dependencies=""/>
      <Unknown index="962" dependencies=""/>
      <Unknown index="963" dependencies=""/>
      <Unknown index="964" dependencies=""/>
      <Unknown index="965" dependencies=""/>
      <Unknown index="966" dependencies=""/>
      <Unknown index="967" dependencies=""/>
      <Unknown index="968" dependencies=""/>
      <Unknown index="969" dependencies=""/>
      <Unknown index="970" dependencies=""/>
      <Unknown index="971" dependencies=""/>
      <Unknown index="972" dependencies=""/>
      <Unknown index="973" dependencies=""/>
      <Unknown index="974" dependencies=""/>
      <Unknown index="975" dependencies=""/>
      <Unknown index="976" dependencies=""/>
      <Unknown index="977" dependencies=""/>
      <Unknown index="978" dependencies=""/>
      <Unknown index="979" dependencies=""/>
      <Unknown index="980" dependencies=""/>
      <Unknown index="981" dependencies=""/>
      <Unknown index="982" dependencies=""/>
      <Unknown index="983" dependencies=""/>
      <Unknown index="984" dependencies=""/>
      <Unknown index="985" dependencies=""/>
      <Unknown index="986" dependencies=""/>
      <Unknown index="987" dependencies=""/>
      <Unknown index="988" dependencies=""/>
      <Unknown index="989" dependencies=""/>
      <Unknown index="990" dependencies=""/>
      <Unknown index="991" dependencies=""/>
      <Unknown index="992" dependencies=""/>
      <Unknown index="993" dependencies=""/>
      <Unknown index="994" dependencies=""/>
      <Unknown index="995" dependencies=""/>
      <Unknown index="996" dependencies=""/>
      <Unknown index="997" dependencies=""/>
      <Unknown index="998" dependencies=""/>
      <Unknown index="999" dependencies=""/>
      <Unknown index="1000" dependencies=""/>
      <Unknown index="1001" dependencies=""/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies=""/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies=""/>
      <Unknown index="1043" dependencies=""/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies=""/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies=""/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies=""/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies=""/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies=""/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies=""/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies=""/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies=""/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies=""/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies=""/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies=""/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies=""/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies=""/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies=""/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies=""/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies=""/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies=""/>
      <Unknown index="1078" dependencies=""/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
      <Unknown index="1082" dependencies=""/>
      <Unknown index="1083" dependencies=""/>
      <Unknown index="1084" dependencies=""/>
      <Unknown index="1085" dependencies=""/>
      <Unknown index="1086" dependencies=""/>
      <Unknown index="1087" dependencies=""/>
      <Unknown index="1088" dependencies=""/>
      <Unknown index="1089" dependencies=""/>
      <Unknown index="1090" dependencies=""/>
      <Unknown index="1091" dependencies=""/>
      <Unknown index="1092" dependencies=""/>
      <Unknown index="1093" dependencies=""/>
      <Unknown index="1094" dependencies=""/>
      <Unknown index="1095" dependencies=""/>
      <Unknown index="1096" dependencies=""/>
      <Unknown index="1097" dependencies=""/>
      <Unknown index="1098" dependencies=""/>
      <Unknown index="1099" dependencies=""/>
      <Unknown index="1100" dependencies=""/>
      <Unknown index="1101" dependencies=""/>
      <Unknown index="1102" dependencies=""/>
      <Unknown index="1103" dependencies=""/>
      <Unknown index="1104" dependencies=""/>
      <Unknown index="1105" dependencies=""/>
      <Unknown index="1106" dependencies=""/>
      <Unknown index="1107" dependencies=""/>
      <Unknown index="1108" dependencies=""/>
      <Unknown index="1109" dependencies=""/>
      <Unknown index="1110" dependencies=""/>
      <Unknown index="1111" dependencies=""/>
      <Unknown index="1112" dependencies=""/>
      <Unknown index="1113" dependencies=""/>
      <Unknown index="1114" dependencies=""/>
      <Unknown index="1115" dependencies=""/>
      <Unknown index="1116" dependencies=""/>
      <Unknown index="1117" dependencies=""/>
      <Unknown index="1118" dependencies=""/>
      <Unknown index="1119" dependencies=""/>
      <Unknown index="1120" dependencies=""/>
      <Unknown index="1121" dependencies=""/>
      <Unknown index="1122" dependencies=""/>
      <Unknown index="1123" dependencies=""/>
      <Unknown index="1124" dependencies=""/>
      <Unknown index="1125" dependencies=""/>
      <Unknown index="1126" dependencies=""/>
      <Unknown index="1127" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="693" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="694" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="695" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="696" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="697" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="698" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="699" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="700" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="701" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="702" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="703" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="704" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="705" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="706" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="707" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="708" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="709" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="710" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="711" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="712" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="713" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="714" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="715" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="716" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="717" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="718" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="719" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="720" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="721" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="722" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="723" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="724" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="725" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="726" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="727" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="728" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="729" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="730" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="731" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="732" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="733" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="734" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="735" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="736" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="737" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="738" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="739" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="740" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="741" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="742" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="743" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="744" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="745" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="746" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="747" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="748" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="749" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="750" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="751" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="752" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="753" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="754" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="755" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="756" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="757" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="758" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="759" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="760" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="761" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="762" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="763" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="764" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="765" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="766" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="767" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="768" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="769" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="770" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="771" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="772" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="773" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="774" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="775" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="776" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="777" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="778" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="779" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="780" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="781" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="782" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="783" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="784" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="785" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="786" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="787" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="788" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="789" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="790" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="791" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="792" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="793" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="794" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="795" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="796" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="797" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="798" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="799" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="800" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="801" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="802" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="803" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="804" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="805" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="806" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="807" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="808" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="809" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="810" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="811" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="812" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="813" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="814" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="815" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="816" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="817" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="818" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="819" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="820" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="821" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="822" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="823" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="824" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="825" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="826" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="827" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="828" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="829" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="830" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="831" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="832" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="833" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="834" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="835" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="836" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="837" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="838" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="839" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="840" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="841" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="842" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="843" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="844" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="845" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="846" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="847" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="848" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="849" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="850" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="851" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="852" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="853" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="854" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="855" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="856" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="857" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="858" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="859" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="860" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="861" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="862" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="863" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="864" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="865" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="866" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="867" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="868" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="869" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="870" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="871" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="872" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="873" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="874" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="875" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="876" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="877" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="878" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="879" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="880" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="881" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="882" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="883" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="884" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="885" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="886" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="887" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="888" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="889" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="890" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="891" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="892" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="893" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="894" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="895" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="896" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="897" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="898" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="899" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="900" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="901" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="902" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="903" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="904" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="905" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="906" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="907" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="908" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="909" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="910" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="911" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="912" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="913" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="914" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="915" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="916" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="917" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="918" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="919" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="920" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="921" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="922" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="923" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="924" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="925" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="926" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="927" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="928" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="929" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="930" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="931" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="932" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="933" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="934" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="935" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="936" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="937" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="938" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="939" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="940" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="941" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="942" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="943" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="944" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="945" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="946" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="947" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="948" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="949" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="950" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="951" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="952" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="953" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="954" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="955" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="956" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="957" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="958" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="959" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="960" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="961" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="962" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="963" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="964" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="965" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="966" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="967" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="968" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="969" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="970" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="971" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="972" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="973" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="974" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="975" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="976" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="977" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="978" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="979" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="980" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="981" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="982" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="983" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="984" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="985" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="986" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="987" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="988" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="989" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="990" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="991" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="992" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="993" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="994" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="995" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="996" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="997" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="998" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="999" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1000" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1001" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1002" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1003" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1004" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1005" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1006" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1007" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1008" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1009" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1010" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1011" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1012" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1013" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1014" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1015" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1016" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1017" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1018" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1019" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1020" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1021" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1022" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1023" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1024" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1025" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1026" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1027" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1028" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1029" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1030" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1031" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1032" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1033" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1034" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1035" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1036" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1037" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1038" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1039" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1040" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1041" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1042" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1043" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1044" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1045" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1046" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1047" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1048" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1049" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1050" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1051" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1052" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1053" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1054" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1055" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1056" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1057" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1058" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1059" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1060" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1061" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1062" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1063" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1064" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1065" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1066" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1067" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1068" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1069" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1070" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1071" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1072" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1073" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1074" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1075" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1076" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1077" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1078" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1079" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1080" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1081" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1082" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1083" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1084" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1085" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1086" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1087" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1088" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1089" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1090" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1091" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1092" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1093" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1094" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1095" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1096" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1097" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1098" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1099" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1100" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1101" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1102" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1103" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1104" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1105" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1106" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1107" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1108" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1109" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1110" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1111" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1112" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1113" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1114" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1115" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1116" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1117" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1118" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1119" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1120" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1121" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1122" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1123" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1124" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1125" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1126" dependencies="1 2 3 4 1128 1129"/>
      <Unknown index="1127" dependencies="1 2 3 4 1128 1129"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
