<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="curvebridge_bridge" guid="{16b0c8ae-3bf9-6006-ea22-8cab28ebc59c}" description="curvebridge track–bridge subsystem: route, track irregularity and a multi-span bridge on a curve (modal superposition), loaded by the wheel–rail forces of N wheelsets" generationTool="curvebridge-fmi2 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="bridge" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <ScalarVariable name="speed_kmh" valueReference="0" description="train speed (convective rail velocity v ∂/∂s)" causality="parameter" variability="fixed" initial="exact">
      <Real start="60.0" unit="km/h"/>
    </ScalarVariable>
    <ScalarVariable name="damping_ratio" valueReference="1" description="modal damping ratio of every mode" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="mode_cutoff_hz" valueReference="2" description="keep modes below this frequency" causality="parameter" variability="fixed" initial="exact">
      <Real start="30.0" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity_fade_start_m" valueReference="3" description="chainage where the irregularity starts fading in" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity_fade_m" valueReference="4" description="fade-in length of the irregularity" causality="parameter" variability="fixed" initial="exact">
      <Real start="20.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].s" valueReference="5" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Fy" valueReference="6" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Fz" valueReference="7" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].Mx" valueReference="8" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].reads_rails" valueReference="9" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].s" valueReference="10" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Fy" valueReference="11" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Fz" valueReference="12" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].Mx" valueReference="13" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].reads_rails" valueReference="14" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].s" valueReference="15" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Fy" valueReference="16" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Fz" valueReference="17" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].Mx" valueReference="18" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].reads_rails" valueReference="19" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].s" valueReference="20" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Fy" valueReference="21" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Fz" valueReference="22" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].Mx" valueReference="23" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].reads_rails" valueReference="24" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].s" valueReference="25" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Fy" valueReference="26" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Fz" valueReference="27" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].Mx" valueReference="28" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].reads_rails" valueReference="29" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].s" valueReference="30" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Fy" valueReference="31" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Fz" valueReference="32" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].Mx" valueReference="33" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].reads_rails" valueReference="34" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].s" valueReference="35" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Fy" valueReference="36" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Fz" valueReference="37" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].Mx" valueReference="38" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].reads_rails" valueReference="39" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].s" valueReference="40" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Fy" valueReference="41" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Fz" valueReference="42" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].Mx" valueReference="43" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].reads_rails" valueReference="44" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].s" valueReference="45" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Fy" valueReference="46" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Fz" valueReference="47" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].Mx" valueReference="48" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].reads_rails" valueReference="49" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].s" valueReference="50" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Fy" valueReference="51" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Fz" valueReference="52" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].Mx" valueReference="53" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].reads_rails" valueReference="54" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].s" valueReference="55" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Fy" valueReference="56" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Fz" valueReference="57" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].Mx" valueReference="58" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].reads_rails" valueReference="59" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].s" valueReference="60" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Fy" valueReference="61" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Fz" valueReference="62" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].Mx" valueReference="63" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].reads_rails" valueReference="64" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].s" valueReference="65" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Fy" valueReference="66" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Fz" valueReference="67" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].Mx" valueReference="68" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].reads_rails" valueReference="69" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].s" valueReference="70" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Fy" valueReference="71" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Fz" valueReference="72" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].Mx" valueReference="73" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].reads_rails" valueReference="74" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].s" valueReference="75" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Fy" valueReference="76" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Fz" valueReference="77" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].Mx" valueReference="78" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].reads_rails" valueReference="79" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].s" valueReference="80" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Fy" valueReference="81" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Fz" valueReference="82" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].Mx" valueReference="83" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].reads_rails" valueReference="84" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].s" valueReference="85" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Fy" valueReference="86" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Fz" valueReference="87" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].Mx" valueReference="88" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].reads_rails" valueReference="89" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].s" valueReference="90" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Fy" valueReference="91" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Fz" valueReference="92" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].Mx" valueReference="93" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].reads_rails" valueReference="94" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].s" valueReference="95" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Fy" valueReference="96" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Fz" valueReference="97" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].Mx" valueReference="98" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].reads_rails" valueReference="99" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].s" valueReference="100" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Fy" valueReference="101" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Fz" valueReference="102" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].Mx" valueReference="103" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].reads_rails" valueReference="104" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].s" valueReference="105" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Fy" valueReference="106" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Fz" valueReference="107" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].Mx" valueReference="108" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].reads_rails" valueReference="109" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].s" valueReference="110" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Fy" valueReference="111" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Fz" valueReference="112" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].Mx" valueReference="113" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].reads_rails" valueReference="114" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].s" valueReference="115" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Fy" valueReference="116" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Fz" valueReference="117" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].Mx" valueReference="118" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].reads_rails" valueReference="119" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].s" valueReference="120" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Fy" valueReference="121" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Fz" valueReference="122" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].Mx" valueReference="123" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].reads_rails" valueReference="124" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].s" valueReference="125" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Fy" valueReference="126" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Fz" valueReference="127" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].Mx" valueReference="128" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].reads_rails" valueReference="129" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].s" valueReference="130" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Fy" valueReference="131" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Fz" valueReference="132" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].Mx" valueReference="133" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].reads_rails" valueReference="134" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].s" valueReference="135" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Fy" valueReference="136" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Fz" valueReference="137" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].Mx" valueReference="138" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].reads_rails" valueReference="139" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].s" valueReference="140" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Fy" valueReference="141" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Fz" valueReference="142" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].Mx" valueReference="143" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].reads_rails" valueReference="144" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].s" valueReference="145" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Fy" valueReference="146" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Fz" valueReference="147" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].Mx" valueReference="148" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].reads_rails" valueReference="149" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].s" valueReference="150" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Fy" valueReference="151" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Fz" valueReference="152" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].Mx" valueReference="153" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].reads_rails" valueReference="154" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].s" valueReference="155" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Fy" valueReference="156" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Fz" valueReference="157" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].Mx" valueReference="158" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].reads_rails" valueReference="159" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].s" valueReference="160" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Fy" valueReference="161" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Fz" valueReference="162" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].Mx" valueReference="163" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].reads_rails" valueReference="164" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].s" valueReference="165" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Fy" valueReference="166" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Fz" valueReference="167" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].Mx" valueReference="168" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].reads_rails" valueReference="169" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].s" valueReference="170" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Fy" valueReference="171" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Fz" valueReference="172" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].Mx" valueReference="173" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].reads_rails" valueReference="174" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].s" valueReference="175" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Fy" valueReference="176" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Fz" valueReference="177" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].Mx" valueReference="178" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].reads_rails" valueReference="179" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].s" valueReference="180" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Fy" valueReference="181" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Fz" valueReference="182" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].Mx" valueReference="183" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].reads_rails" valueReference="184" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].s" valueReference="185" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Fy" valueReference="186" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Fz" valueReference="187" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].Mx" valueReference="188" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].reads_rails" valueReference="189" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].s" valueReference="190" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Fy" valueReference="191" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Fz" valueReference="192" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].Mx" valueReference="193" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].reads_rails" valueReference="194" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].s" valueReference="195" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Fy" valueReference="196" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Fz" valueReference="197" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].Mx" valueReference="198" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].reads_rails" valueReference="199" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].s" valueReference="200" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Fy" valueReference="201" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Fz" valueReference="202" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].Mx" valueReference="203" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].reads_rails" valueReference="204" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].s" valueReference="205" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Fy" valueReference="206" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Fz" valueReference="207" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].Mx" valueReference="208" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].reads_rails" valueReference="209" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].s" valueReference="210" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Fy" valueReference="211" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Fz" valueReference="212" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].Mx" valueReference="213" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].reads_rails" valueReference="214" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].s" valueReference="215" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Fy" valueReference="216" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Fz" valueReference="217" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].Mx" valueReference="218" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].reads_rails" valueReference="219" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].s" valueReference="220" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Fy" valueReference="221" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Fz" valueReference="222" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].Mx" valueReference="223" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].reads_rails" valueReference="224" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].s" valueReference="225" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Fy" valueReference="226" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Fz" valueReference="227" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].Mx" valueReference="228" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].reads_rails" valueReference="229" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].s" valueReference="230" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Fy" valueReference="231" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Fz" valueReference="232" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].Mx" valueReference="233" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].reads_rails" valueReference="234" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].s" valueReference="235" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Fy" valueReference="236" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Fz" valueReference="237" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].Mx" valueReference="238" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].reads_rails" valueReference="239" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].s" valueReference="240" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Fy" valueReference="241" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Fz" valueReference="242" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].Mx" valueReference="243" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].reads_rails" valueReference="244" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].s" valueReference="245" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Fy" valueReference="246" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Fz" valueReference="247" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].Mx" valueReference="248" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].reads_rails" valueReference="249" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].s" valueReference="250" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Fy" valueReference="251" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Fz" valueReference="252" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].Mx" valueReference="253" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].reads_rails" valueReference="254" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].s" valueReference="255" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Fy" valueReference="256" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Fz" valueReference="257" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].Mx" valueReference="258" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].reads_rails" valueReference="259" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].s" valueReference="260" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Fy" valueReference="261" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Fz" valueReference="262" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].Mx" valueReference="263" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].reads_rails" valueReference="264" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].s" valueReference="265" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Fy" valueReference="266" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Fz" valueReference="267" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].Mx" valueReference="268" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].reads_rails" valueReference="269" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].s" valueReference="270" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Fy" valueReference="271" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Fz" valueReference="272" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].Mx" valueReference="273" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].reads_rails" valueReference="274" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].s" valueReference="275" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Fy" valueReference="276" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Fz" valueReference="277" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].Mx" valueReference="278" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].reads_rails" valueReference="279" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].s" valueReference="280" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Fy" valueReference="281" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Fz" valueReference="282" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].Mx" valueReference="283" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].reads_rails" valueReference="284" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].s" valueReference="285" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Fy" valueReference="286" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Fz" valueReference="287" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].Mx" valueReference="288" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].reads_rails" valueReference="289" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].s" valueReference="290" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Fy" valueReference="291" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Fz" valueReference="292" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].Mx" valueReference="293" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].reads_rails" valueReference="294" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].s" valueReference="295" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Fy" valueReference="296" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Fz" valueReference="297" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].Mx" valueReference="298" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].reads_rails" valueReference="299" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].s" valueReference="300" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Fy" valueReference="301" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Fz" valueReference="302" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].Mx" valueReference="303" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].reads_rails" valueReference="304" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].s" valueReference="305" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Fy" valueReference="306" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Fz" valueReference="307" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].Mx" valueReference="308" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].reads_rails" valueReference="309" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].s" valueReference="310" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Fy" valueReference="311" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Fz" valueReference="312" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].Mx" valueReference="313" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].reads_rails" valueReference="314" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].s" valueReference="315" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Fy" valueReference="316" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Fz" valueReference="317" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].Mx" valueReference="318" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].reads_rails" valueReference="319" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].s" valueReference="320" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Fy" valueReference="321" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Fz" valueReference="322" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].Mx" valueReference="323" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].reads_rails" valueReference="324" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].s" valueReference="325" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Fy" valueReference="326" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Fz" valueReference="327" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].Mx" valueReference="328" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].reads_rails" valueReference="329" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].s" valueReference="330" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Fy" valueReference="331" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Fz" valueReference="332" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].Mx" valueReference="333" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].reads_rails" valueReference="334" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].s" valueReference="335" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Fy" valueReference="336" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Fz" valueReference="337" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].Mx" valueReference="338" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].reads_rails" valueReference="339" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].s" valueReference="340" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Fy" valueReference="341" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Fz" valueReference="342" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].Mx" valueReference="343" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].reads_rails" valueReference="344" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].s" valueReference="345" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Fy" valueReference="346" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Fz" valueReference="347" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].Mx" valueReference="348" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].reads_rails" valueReference="349" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].s" valueReference="350" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Fy" valueReference="351" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Fz" valueReference="352" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].Mx" valueReference="353" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].reads_rails" valueReference="354" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].s" valueReference="355" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Fy" valueReference="356" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Fz" valueReference="357" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].Mx" valueReference="358" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].reads_rails" valueReference="359" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].s" valueReference="360" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Fy" valueReference="361" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Fz" valueReference="362" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].Mx" valueReference="363" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].reads_rails" valueReference="364" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].s" valueReference="365" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Fy" valueReference="366" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Fz" valueReference="367" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].Mx" valueReference="368" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].reads_rails" valueReference="369" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].s" valueReference="370" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Fy" valueReference="371" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Fz" valueReference="372" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].Mx" valueReference="373" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].reads_rails" valueReference="374" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].s" valueReference="375" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Fy" valueReference="376" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Fz" valueReference="377" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].Mx" valueReference="378" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].reads_rails" valueReference="379" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].s" valueReference="380" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Fy" valueReference="381" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Fz" valueReference="382" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].Mx" valueReference="383" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].reads_rails" valueReference="384" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].s" valueReference="385" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Fy" valueReference="386" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Fz" valueReference="387" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].Mx" valueReference="388" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].reads_rails" valueReference="389" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].s" valueReference="390" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Fy" valueReference="391" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Fz" valueReference="392" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].Mx" valueReference="393" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].reads_rails" valueReference="394" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].s" valueReference="395" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Fy" valueReference="396" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Fz" valueReference="397" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].Mx" valueReference="398" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].reads_rails" valueReference="399" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].s" valueReference="400" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Fy" valueReference="401" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Fz" valueReference="402" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].Mx" valueReference="403" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].reads_rails" valueReference="404" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].s" valueReference="405" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Fy" valueReference="406" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Fz" valueReference="407" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].Mx" valueReference="408" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].reads_rails" valueReference="409" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].s" valueReference="410" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Fy" valueReference="411" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Fz" valueReference="412" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].Mx" valueReference="413" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].reads_rails" valueReference="414" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].s" valueReference="415" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Fy" valueReference="416" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Fz" valueReference="417" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].Mx" valueReference="418" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].reads_rails" valueReference="419" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].s" valueReference="420" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Fy" valueReference="421" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Fz" valueReference="422" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].Mx" valueReference="423" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].reads_rails" valueReference="424" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].s" valueReference="425" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Fy" valueReference="426" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Fz" valueReference="427" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].Mx" valueReference="428" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].reads_rails" valueReference="429" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].s" valueReference="430" description="chainage of the wheelset" causality="input" variability="continuous">
      <Real start="-1000000000.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Fy" valueReference="431" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Fz" valueReference="432" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].Mx" valueReference="433" description="force/moment of the wheelset on the rails, moving track frame" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].reads_rails" valueReference="434" description="1: the train reads this wheelset&apos;s rail outputs in the coming step; 0: it does not, and they are not computed (they keep their last values)" causality="input" variability="continuous">
      <Real start="1.0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_y" valueReference="435" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_z" valueReference="436" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_roll" valueReference="437" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vy" valueReference="438" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vz" valueReference="439" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].rail_vroll" valueReference="440" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].curvature" valueReference="441" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[0].cant" valueReference="442" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_y" valueReference="443" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_z" valueReference="444" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_roll" valueReference="445" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vy" valueReference="446" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vz" valueReference="447" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].rail_vroll" valueReference="448" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].curvature" valueReference="449" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[1].cant" valueReference="450" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_y" valueReference="451" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_z" valueReference="452" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_roll" valueReference="453" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vy" valueReference="454" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vz" valueReference="455" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].rail_vroll" valueReference="456" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].curvature" valueReference="457" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[2].cant" valueReference="458" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_y" valueReference="459" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_z" valueReference="460" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_roll" valueReference="461" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vy" valueReference="462" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vz" valueReference="463" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].rail_vroll" valueReference="464" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].curvature" valueReference="465" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[3].cant" valueReference="466" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_y" valueReference="467" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_z" valueReference="468" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_roll" valueReference="469" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vy" valueReference="470" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vz" valueReference="471" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].rail_vroll" valueReference="472" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].curvature" valueReference="473" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[4].cant" valueReference="474" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_y" valueReference="475" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_z" valueReference="476" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_roll" valueReference="477" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vy" valueReference="478" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vz" valueReference="479" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].rail_vroll" valueReference="480" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].curvature" valueReference="481" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[5].cant" valueReference="482" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_y" valueReference="483" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_z" valueReference="484" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_roll" valueReference="485" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vy" valueReference="486" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vz" valueReference="487" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].rail_vroll" valueReference="488" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].curvature" valueReference="489" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[6].cant" valueReference="490" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_y" valueReference="491" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_z" valueReference="492" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_roll" valueReference="493" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vy" valueReference="494" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vz" valueReference="495" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].rail_vroll" valueReference="496" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].curvature" valueReference="497" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[7].cant" valueReference="498" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_y" valueReference="499" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_z" valueReference="500" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_roll" valueReference="501" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vy" valueReference="502" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vz" valueReference="503" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].rail_vroll" valueReference="504" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].curvature" valueReference="505" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[8].cant" valueReference="506" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_y" valueReference="507" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_z" valueReference="508" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_roll" valueReference="509" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vy" valueReference="510" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vz" valueReference="511" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].rail_vroll" valueReference="512" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].curvature" valueReference="513" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[9].cant" valueReference="514" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_y" valueReference="515" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_z" valueReference="516" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_roll" valueReference="517" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vy" valueReference="518" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vz" valueReference="519" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].rail_vroll" valueReference="520" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].curvature" valueReference="521" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[10].cant" valueReference="522" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_y" valueReference="523" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_z" valueReference="524" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_roll" valueReference="525" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vy" valueReference="526" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vz" valueReference="527" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].rail_vroll" valueReference="528" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].curvature" valueReference="529" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[11].cant" valueReference="530" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_y" valueReference="531" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_z" valueReference="532" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_roll" valueReference="533" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vy" valueReference="534" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vz" valueReference="535" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].rail_vroll" valueReference="536" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].curvature" valueReference="537" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[12].cant" valueReference="538" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_y" valueReference="539" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_z" valueReference="540" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_roll" valueReference="541" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vy" valueReference="542" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vz" valueReference="543" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].rail_vroll" valueReference="544" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].curvature" valueReference="545" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[13].cant" valueReference="546" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_y" valueReference="547" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_z" valueReference="548" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_roll" valueReference="549" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vy" valueReference="550" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vz" valueReference="551" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].rail_vroll" valueReference="552" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].curvature" valueReference="553" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[14].cant" valueReference="554" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_y" valueReference="555" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_z" valueReference="556" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_roll" valueReference="557" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vy" valueReference="558" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vz" valueReference="559" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].rail_vroll" valueReference="560" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].curvature" valueReference="561" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[15].cant" valueReference="562" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_y" valueReference="563" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_z" valueReference="564" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_roll" valueReference="565" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vy" valueReference="566" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vz" valueReference="567" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].rail_vroll" valueReference="568" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].curvature" valueReference="569" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[16].cant" valueReference="570" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_y" valueReference="571" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_z" valueReference="572" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_roll" valueReference="573" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vy" valueReference="574" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vz" valueReference="575" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].rail_vroll" valueReference="576" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].curvature" valueReference="577" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[17].cant" valueReference="578" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_y" valueReference="579" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_z" valueReference="580" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_roll" valueReference="581" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vy" valueReference="582" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vz" valueReference="583" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].rail_vroll" valueReference="584" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].curvature" valueReference="585" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[18].cant" valueReference="586" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_y" valueReference="587" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_z" valueReference="588" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_roll" valueReference="589" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vy" valueReference="590" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vz" valueReference="591" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].rail_vroll" valueReference="592" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].curvature" valueReference="593" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[19].cant" valueReference="594" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_y" valueReference="595" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_z" valueReference="596" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_roll" valueReference="597" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vy" valueReference="598" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vz" valueReference="599" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].rail_vroll" valueReference="600" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].curvature" valueReference="601" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[20].cant" valueReference="602" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_y" valueReference="603" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_z" valueReference="604" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_roll" valueReference="605" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vy" valueReference="606" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vz" valueReference="607" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].rail_vroll" valueReference="608" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].curvature" valueReference="609" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[21].cant" valueReference="610" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_y" valueReference="611" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_z" valueReference="612" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_roll" valueReference="613" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vy" valueReference="614" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vz" valueReference="615" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].rail_vroll" valueReference="616" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].curvature" valueReference="617" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[22].cant" valueReference="618" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_y" valueReference="619" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_z" valueReference="620" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_roll" valueReference="621" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vy" valueReference="622" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vz" valueReference="623" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].rail_vroll" valueReference="624" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].curvature" valueReference="625" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[23].cant" valueReference="626" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_y" valueReference="627" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_z" valueReference="628" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_roll" valueReference="629" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vy" valueReference="630" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vz" valueReference="631" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].rail_vroll" valueReference="632" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].curvature" valueReference="633" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[24].cant" valueReference="634" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_y" valueReference="635" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_z" valueReference="636" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_roll" valueReference="637" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vy" valueReference="638" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vz" valueReference="639" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].rail_vroll" valueReference="640" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].curvature" valueReference="641" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[25].cant" valueReference="642" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_y" valueReference="643" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_z" valueReference="644" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_roll" valueReference="645" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vy" valueReference="646" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vz" valueReference="647" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].rail_vroll" valueReference="648" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].curvature" valueReference="649" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[26].cant" valueReference="650" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_y" valueReference="651" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_z" valueReference="652" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_roll" valueReference="653" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vy" valueReference="654" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vz" valueReference="655" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].rail_vroll" valueReference="656" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].curvature" valueReference="657" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[27].cant" valueReference="658" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_y" valueReference="659" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_z" valueReference="660" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_roll" valueReference="661" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vy" valueReference="662" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vz" valueReference="663" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].rail_vroll" valueReference="664" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].curvature" valueReference="665" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[28].cant" valueReference="666" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_y" valueReference="667" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_z" valueReference="668" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_roll" valueReference="669" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vy" valueReference="670" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vz" valueReference="671" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].rail_vroll" valueReference="672" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].curvature" valueReference="673" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[29].cant" valueReference="674" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_y" valueReference="675" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_z" valueReference="676" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_roll" valueReference="677" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vy" valueReference="678" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vz" valueReference="679" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].rail_vroll" valueReference="680" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].curvature" valueReference="681" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[30].cant" valueReference="682" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_y" valueReference="683" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_z" valueReference="684" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_roll" valueReference="685" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vy" valueReference="686" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vz" valueReference="687" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].rail_vroll" valueReference="688" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].curvature" valueReference="689" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[31].cant" valueReference="690" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_y" valueReference="691" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_z" valueReference="692" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_roll" valueReference="693" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vy" valueReference="694" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vz" valueReference="695" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].rail_vroll" valueReference="696" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].curvature" valueReference="697" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[32].cant" valueReference="698" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_y" valueReference="699" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_z" valueReference="700" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_roll" valueReference="701" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vy" valueReference="702" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vz" valueReference="703" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].rail_vroll" valueReference="704" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].curvature" valueReference="705" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[33].cant" valueReference="706" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_y" valueReference="707" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_z" valueReference="708" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_roll" valueReference="709" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vy" valueReference="710" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vz" valueReference="711" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].rail_vroll" valueReference="712" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].curvature" valueReference="713" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[34].cant" valueReference="714" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_y" valueReference="715" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_z" valueReference="716" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_roll" valueReference="717" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vy" valueReference="718" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vz" valueReference="719" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].rail_vroll" valueReference="720" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].curvature" valueReference="721" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[35].cant" valueReference="722" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_y" valueReference="723" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_z" valueReference="724" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_roll" valueReference="725" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vy" valueReference="726" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vz" valueReference="727" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].rail_vroll" valueReference="728" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].curvature" valueReference="729" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[36].cant" valueReference="730" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_y" valueReference="731" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_z" valueReference="732" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_roll" valueReference="733" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vy" valueReference="734" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vz" valueReference="735" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].rail_vroll" valueReference="736" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].curvature" valueReference="737" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[37].cant" valueReference="738" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_y" valueReference="739" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_z" valueReference="740" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_roll" valueReference="741" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vy" valueReference="742" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vz" valueReference="743" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].rail_vroll" valueReference="744" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].curvature" valueReference="745" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[38].cant" valueReference="746" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_y" valueReference="747" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_z" valueReference="748" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_roll" valueReference="749" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vy" valueReference="750" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vz" valueReference="751" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].rail_vroll" valueReference="752" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].curvature" valueReference="753" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[39].cant" valueReference="754" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_y" valueReference="755" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_z" valueReference="756" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_roll" valueReference="757" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vy" valueReference="758" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vz" valueReference="759" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].rail_vroll" valueReference="760" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].curvature" valueReference="761" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[40].cant" valueReference="762" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_y" valueReference="763" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_z" valueReference="764" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_roll" valueReference="765" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vy" valueReference="766" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vz" valueReference="767" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].rail_vroll" valueReference="768" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].curvature" valueReference="769" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[41].cant" valueReference="770" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_y" valueReference="771" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_z" valueReference="772" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_roll" valueReference="773" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vy" valueReference="774" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vz" valueReference="775" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].rail_vroll" valueReference="776" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].curvature" valueReference="777" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[42].cant" valueReference="778" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_y" valueReference="779" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_z" valueReference="780" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_roll" valueReference="781" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vy" valueReference="782" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vz" valueReference="783" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].rail_vroll" valueReference="784" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].curvature" valueReference="785" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[43].cant" valueReference="786" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_y" valueReference="787" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_z" valueReference="788" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_roll" valueReference="789" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vy" valueReference="790" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vz" valueReference="791" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].rail_vroll" valueReference="792" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].curvature" valueReference="793" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[44].cant" valueReference="794" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_y" valueReference="795" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_z" valueReference="796" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_roll" valueReference="797" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vy" valueReference="798" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vz" valueReference="799" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].rail_vroll" valueReference="800" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].curvature" valueReference="801" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[45].cant" valueReference="802" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_y" valueReference="803" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_z" valueReference="804" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_roll" valueReference="805" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vy" valueReference="806" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vz" valueReference="807" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].rail_vroll" valueReference="808" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].curvature" valueReference="809" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[46].cant" valueReference="810" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_y" valueReference="811" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_z" valueReference="812" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_roll" valueReference="813" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vy" valueReference="814" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vz" valueReference="815" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].rail_vroll" valueReference="816" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].curvature" valueReference="817" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[47].cant" valueReference="818" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_y" valueReference="819" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_z" valueReference="820" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_roll" valueReference="821" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vy" valueReference="822" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vz" valueReference="823" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].rail_vroll" valueReference="824" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].curvature" valueReference="825" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[48].cant" valueReference="826" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_y" valueReference="827" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_z" valueReference="828" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_roll" valueReference="829" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vy" valueReference="830" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vz" valueReference="831" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].rail_vroll" valueReference="832" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].curvature" valueReference="833" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[49].cant" valueReference="834" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_y" valueReference="835" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_z" valueReference="836" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_roll" valueReference="837" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vy" valueReference="838" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vz" valueReference="839" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].rail_vroll" valueReference="840" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].curvature" valueReference="841" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[50].cant" valueReference="842" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_y" valueReference="843" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_z" valueReference="844" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_roll" valueReference="845" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vy" valueReference="846" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vz" valueReference="847" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].rail_vroll" valueReference="848" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].curvature" valueReference="849" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[51].cant" valueReference="850" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_y" valueReference="851" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_z" valueReference="852" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_roll" valueReference="853" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vy" valueReference="854" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vz" valueReference="855" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].rail_vroll" valueReference="856" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].curvature" valueReference="857" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[52].cant" valueReference="858" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_y" valueReference="859" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_z" valueReference="860" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_roll" valueReference="861" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vy" valueReference="862" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vz" valueReference="863" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].rail_vroll" valueReference="864" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].curvature" valueReference="865" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[53].cant" valueReference="866" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_y" valueReference="867" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_z" valueReference="868" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_roll" valueReference="869" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vy" valueReference="870" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vz" valueReference="871" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].rail_vroll" valueReference="872" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].curvature" valueReference="873" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[54].cant" valueReference="874" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_y" valueReference="875" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_z" valueReference="876" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_roll" valueReference="877" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vy" valueReference="878" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vz" valueReference="879" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].rail_vroll" valueReference="880" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].curvature" valueReference="881" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[55].cant" valueReference="882" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_y" valueReference="883" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_z" valueReference="884" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_roll" valueReference="885" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vy" valueReference="886" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vz" valueReference="887" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].rail_vroll" valueReference="888" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].curvature" valueReference="889" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[56].cant" valueReference="890" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_y" valueReference="891" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_z" valueReference="892" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_roll" valueReference="893" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vy" valueReference="894" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vz" valueReference="895" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].rail_vroll" valueReference="896" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].curvature" valueReference="897" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[57].cant" valueReference="898" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_y" valueReference="899" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_z" valueReference="900" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_roll" valueReference="901" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vy" valueReference="902" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vz" valueReference="903" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].rail_vroll" valueReference="904" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].curvature" valueReference="905" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[58].cant" valueReference="906" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_y" valueReference="907" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_z" valueReference="908" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_roll" valueReference="909" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vy" valueReference="910" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vz" valueReference="911" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].rail_vroll" valueReference="912" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].curvature" valueReference="913" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[59].cant" valueReference="914" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_y" valueReference="915" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_z" valueReference="916" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_roll" valueReference="917" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vy" valueReference="918" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vz" valueReference="919" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].rail_vroll" valueReference="920" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].curvature" valueReference="921" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[60].cant" valueReference="922" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_y" valueReference="923" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_z" valueReference="924" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_roll" valueReference="925" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vy" valueReference="926" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vz" valueReference="927" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].rail_vroll" valueReference="928" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].curvature" valueReference="929" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[61].cant" valueReference="930" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_y" valueReference="931" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_z" valueReference="932" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_roll" valueReference="933" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vy" valueReference="934" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vz" valueReference="935" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].rail_vroll" valueReference="936" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].curvature" valueReference="937" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[62].cant" valueReference="938" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_y" valueReference="939" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_z" valueReference="940" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_roll" valueReference="941" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vy" valueReference="942" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vz" valueReference="943" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].rail_vroll" valueReference="944" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].curvature" valueReference="945" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[63].cant" valueReference="946" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_y" valueReference="947" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_z" valueReference="948" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_roll" valueReference="949" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vy" valueReference="950" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vz" valueReference="951" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].rail_vroll" valueReference="952" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].curvature" valueReference="953" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[64].cant" valueReference="954" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_y" valueReference="955" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_z" valueReference="956" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_roll" valueReference="957" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vy" valueReference="958" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vz" valueReference="959" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].rail_vroll" valueReference="960" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].curvature" valueReference="961" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[65].cant" valueReference="962" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_y" valueReference="963" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_z" valueReference="964" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_roll" valueReference="965" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vy" valueReference="966" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vz" valueReference="967" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].rail_vroll" valueReference="968" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].curvature" valueReference="969" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[66].cant" valueReference="970" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_y" valueReference="971" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_z" valueReference="972" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_roll" valueReference="973" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vy" valueReference="974" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vz" valueReference="975" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].rail_vroll" valueReference="976" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].curvature" valueReference="977" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[67].cant" valueReference="978" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_y" valueReference="979" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_z" valueReference="980" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_roll" valueReference="981" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vy" valueReference="982" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vz" valueReference="983" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].rail_vroll" valueReference="984" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].curvature" valueReference="985" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[68].cant" valueReference="986" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_y" valueReference="987" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_z" valueReference="988" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_roll" valueReference="989" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vy" valueReference="990" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vz" valueReference="991" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].rail_vroll" valueReference="992" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].curvature" valueReference="993" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[69].cant" valueReference="994" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_y" valueReference="995" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_z" valueReference="996" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_roll" valueReference="997" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vy" valueReference="998" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vz" valueReference="999" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].rail_vroll" valueReference="1000" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].curvature" valueReference="1001" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[70].cant" valueReference="1002" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_y" valueReference="1003" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_z" valueReference="1004" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_roll" valueReference="1005" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vy" valueReference="1006" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vz" valueReference="1007" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].rail_vroll" valueReference="1008" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].curvature" valueReference="1009" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[71].cant" valueReference="1010" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_y" valueReference="1011" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_z" valueReference="1012" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_roll" valueReference="1013" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vy" valueReference="1014" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vz" valueReference="1015" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].rail_vroll" valueReference="1016" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].curvature" valueReference="1017" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[72].cant" valueReference="1018" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_y" valueReference="1019" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_z" valueReference="1020" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_roll" valueReference="1021" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vy" valueReference="1022" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vz" valueReference="1023" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].rail_vroll" valueReference="1024" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].curvature" valueReference="1025" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[73].cant" valueReference="1026" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_y" valueReference="1027" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_z" valueReference="1028" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_roll" valueReference="1029" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vy" valueReference="1030" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vz" valueReference="1031" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].rail_vroll" valueReference="1032" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].curvature" valueReference="1033" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[74].cant" valueReference="1034" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_y" valueReference="1035" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_z" valueReference="1036" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_roll" valueReference="1037" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vy" valueReference="1038" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vz" valueReference="1039" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].rail_vroll" valueReference="1040" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].curvature" valueReference="1041" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[75].cant" valueReference="1042" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_y" valueReference="1043" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_z" valueReference="1044" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_roll" valueReference="1045" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vy" valueReference="1046" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vz" valueReference="1047" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].rail_vroll" valueReference="1048" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].curvature" valueReference="1049" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[76].cant" valueReference="1050" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_y" valueReference="1051" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_z" valueReference="1052" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_roll" valueReference="1053" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vy" valueReference="1054" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vz" valueReference="1055" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].rail_vroll" valueReference="1056" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].curvature" valueReference="1057" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[77].cant" valueReference="1058" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_y" valueReference="1059" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_z" valueReference="1060" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_roll" valueReference="1061" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vy" valueReference="1062" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vz" valueReference="1063" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].rail_vroll" valueReference="1064" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].curvature" valueReference="1065" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[78].cant" valueReference="1066" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_y" valueReference="1067" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_z" valueReference="1068" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_roll" valueReference="1069" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vy" valueReference="1070" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vz" valueReference="1071" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].rail_vroll" valueReference="1072" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].curvature" valueReference="1073" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[79].cant" valueReference="1074" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_y" valueReference="1075" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_z" valueReference="1076" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_roll" valueReference="1077" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vy" valueReference="1078" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vz" valueReference="1079" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].rail_vroll" valueReference="1080" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].curvature" valueReference="1081" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[80].cant" valueReference="1082" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_y" valueReference="1083" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_z" valueReference="1084" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_roll" valueReference="1085" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vy" valueReference="1086" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vz" valueReference="1087" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].rail_vroll" valueReference="1088" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].curvature" valueReference="1089" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[81].cant" valueReference="1090" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_y" valueReference="1091" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_z" valueReference="1092" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_roll" valueReference="1093" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vy" valueReference="1094" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vz" valueReference="1095" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].rail_vroll" valueReference="1096" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].curvature" valueReference="1097" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[82].cant" valueReference="1098" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_y" valueReference="1099" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_z" valueReference="1100" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_roll" valueReference="1101" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vy" valueReference="1102" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vz" valueReference="1103" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].rail_vroll" valueReference="1104" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].curvature" valueReference="1105" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[83].cant" valueReference="1106" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_y" valueReference="1107" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_z" valueReference="1108" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_roll" valueReference="1109" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vy" valueReference="1110" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vz" valueReference="1111" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].rail_vroll" valueReference="1112" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].curvature" valueReference="1113" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[84].cant" valueReference="1114" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_y" valueReference="1115" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_z" valueReference="1116" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_roll" valueReference="1117" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vy" valueReference="1118" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vz" valueReference="1119" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].rail_vroll" valueReference="1120" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].curvature" valueReference="1121" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/m"/>
    </ScalarVariable>
    <ScalarVariable name="wheelset[85].cant" valueReference="1122" description="rail under the wheelset (bridge + irregularity) / track geometry" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_lateral_disp" valueReference="1123" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_lateral_disp_peak" valueReference="1124" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_lateral_acc" valueReference="1125" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_lateral_acc_peak" valueReference="1126" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_vertical_disp" valueReference="1127" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_vertical_disp_peak" valueReference="1128" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_vertical_acc" valueReference="1129" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[0].midspan_vertical_acc_peak" valueReference="1130" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_lateral_disp" valueReference="1131" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_lateral_disp_peak" valueReference="1132" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_lateral_acc" valueReference="1133" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_lateral_acc_peak" valueReference="1134" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_vertical_disp" valueReference="1135" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_vertical_disp_peak" valueReference="1136" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_vertical_acc" valueReference="1137" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[1].midspan_vertical_acc_peak" valueReference="1138" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_lateral_disp" valueReference="1139" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_lateral_disp_peak" valueReference="1140" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_lateral_acc" valueReference="1141" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_lateral_acc_peak" valueReference="1142" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_vertical_disp" valueReference="1143" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_vertical_disp_peak" valueReference="1144" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_vertical_acc" valueReference="1145" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[2].midspan_vertical_acc_peak" valueReference="1146" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_lateral_disp" valueReference="1147" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_lateral_disp_peak" valueReference="1148" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_lateral_acc" valueReference="1149" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_lateral_acc_peak" valueReference="1150" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_vertical_disp" valueReference="1151" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_vertical_disp_peak" valueReference="1152" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_vertical_acc" valueReference="1153" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[3].midspan_vertical_acc_peak" valueReference="1154" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_lateral_disp" valueReference="1155" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_lateral_disp_peak" valueReference="1156" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_lateral_acc" valueReference="1157" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_lateral_acc_peak" valueReference="1158" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_vertical_disp" valueReference="1159" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_vertical_disp_peak" valueReference="1160" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_vertical_acc" valueReference="1161" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="span[4].midspan_vertical_acc_peak" valueReference="1162" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[0].top_lateral_disp" valueReference="1163" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[0].top_lateral_disp_peak" valueReference="1164" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[0].top_lateral_acc" valueReference="1165" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[0].top_lateral_acc_peak" valueReference="1166" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[1].top_lateral_disp" valueReference="1167" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[1].top_lateral_disp_peak" valueReference="1168" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[1].top_lateral_acc" valueReference="1169" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[1].top_lateral_acc_peak" valueReference="1170" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[2].top_lateral_disp" valueReference="1171" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[2].top_lateral_disp_peak" valueReference="1172" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[2].top_lateral_acc" valueReference="1173" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[2].top_lateral_acc_peak" valueReference="1174" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[3].top_lateral_disp" valueReference="1175" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[3].top_lateral_disp_peak" valueReference="1176" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pier[3].top_lateral_acc" valueReference="1177" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pier[3].top_lateral_acc_peak" valueReference="1178" description="monitored response" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity_class" valueReference="0" description="FRA class 1–6, 0 = no irregularity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity_seed" valueReference="1" description="seed of the irregularity phases: its low 32 bits (irregularity_seed_high holds the rest)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="min_modes" valueReference="2" description="keep at least this many modes" causality="parameter" variability="fixed" initial="exact">
      <Integer start="20"/>
    </ScalarVariable>
    <ScalarVariable name="bridge_id" valueReference="0" description="which bridge of the inventory" causality="parameter" variability="fixed" initial="exact">
      <String start="R400"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity_seed_high" valueReference="3" description="high 32 bits of the 64-bit irregularity seed (irregularity_seed holds the low 32)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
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
      <Unknown index="1128" dependencies=""/>
      <Unknown index="1129" dependencies=""/>
      <Unknown index="1130" dependencies=""/>
      <Unknown index="1131" dependencies=""/>
      <Unknown index="1132" dependencies=""/>
      <Unknown index="1133" dependencies=""/>
      <Unknown index="1134" dependencies=""/>
      <Unknown index="1135" dependencies=""/>
      <Unknown index="1136" dependencies=""/>
      <Unknown index="1137" dependencies=""/>
      <Unknown index="1138" dependencies=""/>
      <Unknown index="1139" dependencies=""/>
      <Unknown index="1140" dependencies=""/>
      <Unknown index="1141" dependencies=""/>
      <Unknown index="1142" dependencies=""/>
      <Unknown index="1143" dependencies=""/>
      <Unknown index="1144" dependencies=""/>
      <Unknown index="1145" dependencies=""/>
      <Unknown index="1146" dependencies=""/>
      <Unknown index="1147" dependencies=""/>
      <Unknown index="1148" dependencies=""/>
      <Unknown index="1149" dependencies=""/>
      <Unknown index="1150" dependencies=""/>
      <Unknown index="1151" dependencies=""/>
      <Unknown index="1152" dependencies=""/>
      <Unknown index="1153" dependencies=""/>
      <Unknown index="1154" dependencies=""/>
      <Unknown index="1155" dependencies=""/>
      <Unknown index="1156" dependencies=""/>
      <Unknown index="1157" dependencies=""/>
      <Unknown index="1158" dependencies=""/>
      <Unknown index="1159" dependencies=""/>
      <Unknown index="1160" dependencies=""/>
      <Unknown index="1161" dependencies=""/>
      <Unknown index="1162" dependencies=""/>
      <Unknown index="1163" dependencies=""/>
      <Unknown index="1164" dependencies=""/>
      <Unknown index="1165" dependencies=""/>
      <Unknown index="1166" dependencies=""/>
      <Unknown index="1167" dependencies=""/>
      <Unknown index="1168" dependencies=""/>
      <Unknown index="1169" dependencies=""/>
      <Unknown index="1170" dependencies=""/>
      <Unknown index="1171" dependencies=""/>
      <Unknown index="1172" dependencies=""/>
      <Unknown index="1173" dependencies=""/>
      <Unknown index="1174" dependencies=""/>
      <Unknown index="1175" dependencies=""/>
      <Unknown index="1176" dependencies=""/>
      <Unknown index="1177" dependencies=""/>
      <Unknown index="1178" dependencies=""/>
      <Unknown index="1179" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="436" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="437" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="438" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="439" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="440" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="441" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="442" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="443" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="444" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="445" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="446" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="447" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="448" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="449" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="450" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="451" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="452" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="453" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="454" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="455" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="456" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="457" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="458" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="459" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="460" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="461" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="462" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="463" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="464" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="465" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="466" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="467" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="468" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="469" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="470" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="471" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="472" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="473" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="474" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="475" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="476" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="477" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="478" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="479" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="480" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="481" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="482" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="483" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="484" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="485" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="486" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="487" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="488" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="489" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="490" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="491" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="492" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="493" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="494" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="495" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="496" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="497" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="498" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="499" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="500" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="501" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="502" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="503" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="504" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="505" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="506" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="507" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="508" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="509" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="510" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="511" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="512" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="513" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="514" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="515" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="516" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="517" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="518" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="519" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="520" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="521" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="522" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="523" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="524" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="525" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="526" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="527" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="528" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="529" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="530" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="531" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="532" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="533" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="534" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="535" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="536" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="537" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="538" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="539" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="540" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="541" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="542" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="543" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="544" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="545" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="546" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="547" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="548" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="549" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="550" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="551" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="552" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="553" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="554" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="555" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="556" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="557" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="558" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="559" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="560" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="561" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="562" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="563" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="564" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="565" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="566" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="567" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="568" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="569" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="570" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="571" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="572" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="573" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="574" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="575" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="576" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="577" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="578" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="579" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="580" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="581" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="582" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="583" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="584" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="585" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="586" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="587" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="588" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="589" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="590" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="591" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="592" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="593" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="594" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="595" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="596" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="597" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="598" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="599" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="600" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="601" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="602" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="603" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="604" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="605" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="606" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="607" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="608" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="609" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="610" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="611" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="612" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="613" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="614" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="615" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="616" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="617" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="618" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="619" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="620" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="621" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="622" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="623" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="624" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="625" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="626" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="627" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="628" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="629" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="630" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="631" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="632" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="633" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="634" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="635" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="636" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="637" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="638" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="639" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="640" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="641" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="642" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="643" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="644" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="645" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="646" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="647" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="648" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="649" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="650" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="651" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="652" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="653" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="654" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="655" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="656" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="657" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="658" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="659" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="660" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="661" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="662" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="663" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="664" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="665" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="666" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="667" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="668" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="669" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="670" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="671" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="672" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="673" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="674" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="675" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="676" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="677" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="678" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="679" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="680" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="681" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="682" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="683" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="684" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="685" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="686" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="687" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="688" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="689" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="690" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="691" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="692" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="693" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="694" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="695" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="696" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="697" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="698" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="699" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="700" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="701" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="702" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="703" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="704" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="705" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="706" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="707" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="708" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="709" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="710" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="711" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="712" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="713" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="714" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="715" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="716" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="717" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="718" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="719" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="720" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="721" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="722" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="723" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="724" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="725" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="726" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="727" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="728" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="729" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="730" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="731" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="732" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="733" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="734" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="735" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="736" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="737" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="738" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="739" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="740" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="741" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="742" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="743" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="744" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="745" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="746" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="747" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="748" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="749" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="750" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="751" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="752" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="753" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="754" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="755" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="756" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="757" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="758" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="759" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="760" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="761" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="762" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="763" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="764" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="765" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="766" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="767" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="768" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="769" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="770" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="771" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="772" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="773" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="774" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="775" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="776" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="777" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="778" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="779" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="780" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="781" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="782" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="783" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="784" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="785" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="786" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="787" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="788" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="789" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="790" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="791" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="792" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="793" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="794" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="795" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="796" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="797" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="798" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="799" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="800" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="801" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="802" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="803" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="804" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="805" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="806" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="807" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="808" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="809" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="810" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="811" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="812" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="813" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="814" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="815" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="816" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="817" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="818" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="819" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="820" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="821" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="822" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="823" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="824" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="825" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="826" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="827" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="828" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="829" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="830" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="831" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="832" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="833" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="834" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="835" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="836" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="837" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="838" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="839" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="840" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="841" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="842" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="843" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="844" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="845" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="846" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="847" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="848" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="849" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="850" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="851" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="852" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="853" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="854" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="855" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="856" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="857" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="858" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="859" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="860" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="861" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="862" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="863" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="864" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="865" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="866" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="867" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="868" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="869" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="870" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="871" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="872" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="873" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="874" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="875" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="876" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="877" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="878" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="879" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="880" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="881" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="882" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="883" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="884" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="885" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="886" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="887" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="888" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="889" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="890" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="891" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="892" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="893" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="894" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="895" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="896" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="897" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="898" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="899" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="900" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="901" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="902" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="903" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="904" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="905" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="906" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="907" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="908" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="909" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="910" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="911" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="912" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="913" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="914" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="915" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="916" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="917" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="918" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="919" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="920" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="921" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="922" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="923" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="924" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="925" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="926" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="927" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="928" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="929" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="930" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="931" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="932" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="933" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="934" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="935" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="936" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="937" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="938" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="939" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="940" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="941" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="942" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="943" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="944" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="945" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="946" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="947" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="948" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="949" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="950" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="951" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="952" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="953" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="954" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="955" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="956" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="957" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="958" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="959" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="960" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="961" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="962" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="963" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="964" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="965" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="966" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="967" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="968" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="969" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="970" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="971" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="972" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="973" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="974" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="975" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="976" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="977" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="978" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="979" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="980" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="981" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="982" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="983" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="984" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="985" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="986" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="987" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="988" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="989" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="990" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="991" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="992" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="993" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="994" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="995" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="996" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="997" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="998" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="999" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1000" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1001" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1002" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1003" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1004" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1005" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1006" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1007" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1008" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1009" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1010" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1011" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1012" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1013" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1014" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1015" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1016" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1017" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1018" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1019" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1020" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1021" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1022" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1023" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1024" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1025" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1026" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1027" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1028" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1029" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1030" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1031" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1032" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1033" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1034" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1035" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1036" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1037" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1038" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1039" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1040" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1041" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1042" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1043" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1044" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1045" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1046" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1047" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1048" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1049" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1050" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1051" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1052" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1053" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1054" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1055" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1056" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1057" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1058" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1059" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1060" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1061" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1062" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1063" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1064" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1065" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1066" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1067" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1068" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1069" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1070" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1071" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1072" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1073" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1074" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1075" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1076" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1077" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1078" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1079" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1080" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1081" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1082" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1083" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1084" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1085" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1086" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1087" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1088" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1089" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1090" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1091" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1092" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1093" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1094" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1095" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1096" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1097" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1098" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1099" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1100" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1101" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1102" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1103" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1104" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1105" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1106" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1107" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1108" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1109" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1110" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1111" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1112" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1113" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1114" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1115" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1116" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1117" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1118" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1119" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1120" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1121" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1122" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1123" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1124" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1125" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1126" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1127" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1128" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1129" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1130" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1131" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1132" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1133" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1134" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1135" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1136" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1137" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1138" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1139" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1140" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1141" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1142" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1143" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1144" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1145" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1146" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1147" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1148" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1149" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1150" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1151" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1152" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1153" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1154" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1155" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1156" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1157" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1158" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1159" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1160" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1161" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1162" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1163" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1164" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1165" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1166" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1167" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1168" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1169" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1170" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1171" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1172" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1173" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1174" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1175" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1176" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1177" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1178" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
      <Unknown index="1179" dependencies="1 2 3 4 5 1180 1181 1182 1183 1184"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
