<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OceanFlow" guid="{92f0bbdf-0071-aee6-c6ce-1e8821f3a37d}" description="Ocean current at the kite&apos;s query points: low-frequency profile (CNAPS, synthetic ADCP, constant or a file) plus the spectral turbulence of eq. 3-13" author="ocean-kite FMU developers" version="0.1.0" generationTool="fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OceanFlow" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informational messages of the model"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="A trace of every FMI function call"/>
    <Category name="logAll" description="Every category above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="600.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="query[1].x" valueReference="0" description="query point 1, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="query[1].y" valueReference="1" description="query point 1, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="query[1].z" valueReference="2" description="query point 1, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="query[2].x" valueReference="3" description="query point 2, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="query[2].y" valueReference="4" description="query point 2, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="query[2].z" valueReference="5" description="query point 2, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="query[3].x" valueReference="6" description="query point 3, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="query[3].y" valueReference="7" description="query point 3, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="query[3].z" valueReference="8" description="query point 3, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="query[4].x" valueReference="9" description="query point 4, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="query[4].y" valueReference="10" description="query point 4, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="query[4].z" valueReference="11" description="query point 4, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="query[5].x" valueReference="12" description="query point 5, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="query[5].y" valueReference="13" description="query point 5, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="query[5].z" valueReference="14" description="query point 5, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="query[6].x" valueReference="15" description="query point 6, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="query[6].y" valueReference="16" description="query point 6, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="query[6].z" valueReference="17" description="query point 6, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="query[7].x" valueReference="18" description="query point 7, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="query[7].y" valueReference="19" description="query point 7, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="query[7].z" valueReference="20" description="query point 7, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="query[8].x" valueReference="21" description="query point 8, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="query[8].y" valueReference="22" description="query point 8, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="query[8].z" valueReference="23" description="query point 8, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="query[9].x" valueReference="24" description="query point 9, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="query[9].y" valueReference="25" description="query point 9, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="query[9].z" valueReference="26" description="query point 9, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="query[10].x" valueReference="27" description="query point 10, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="query[10].y" valueReference="28" description="query point 10, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="query[10].z" valueReference="29" description="query point 10, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="query[11].x" valueReference="30" description="query point 11, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="query[11].y" valueReference="31" description="query point 11, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="query[11].z" valueReference="32" description="query point 11, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="query[12].x" valueReference="33" description="query point 12, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="query[12].y" valueReference="34" description="query point 12, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="query[12].z" valueReference="35" description="query point 12, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="query[13].x" valueReference="36" description="query point 13, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="query[13].y" valueReference="37" description="query point 13, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="query[13].z" valueReference="38" description="query point 13, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="query[14].x" valueReference="39" description="query point 14, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="query[14].y" valueReference="40" description="query point 14, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="query[14].z" valueReference="41" description="query point 14, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="query[15].x" valueReference="42" description="query point 15, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="query[15].y" valueReference="43" description="query point 15, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="query[15].z" valueReference="44" description="query point 15, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="query[16].x" valueReference="45" description="query point 16, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="query[16].y" valueReference="46" description="query point 16, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="query[16].z" valueReference="47" description="query point 16, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="query[17].x" valueReference="48" description="query point 17, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="query[17].y" valueReference="49" description="query point 17, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="query[17].z" valueReference="50" description="query point 17, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="query[18].x" valueReference="51" description="query point 18, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="query[18].y" valueReference="52" description="query point 18, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="query[18].z" valueReference="53" description="query point 18, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="query[19].x" valueReference="54" description="query point 19, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="query[19].y" valueReference="55" description="query point 19, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="query[19].z" valueReference="56" description="query point 19, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="query[20].x" valueReference="57" description="query point 20, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="query[20].y" valueReference="58" description="query point 20, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="query[20].z" valueReference="59" description="query point 20, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="query[21].x" valueReference="60" description="query point 21, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="query[21].y" valueReference="61" description="query point 21, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="query[21].z" valueReference="62" description="query point 21, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="query[22].x" valueReference="63" description="query point 22, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="query[22].y" valueReference="64" description="query point 22, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="query[22].z" valueReference="65" description="query point 22, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="query[23].x" valueReference="66" description="query point 23, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="query[23].y" valueReference="67" description="query point 23, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="query[23].z" valueReference="68" description="query point 23, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="query[24].x" valueReference="69" description="query point 24, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="query[24].y" valueReference="70" description="query point 24, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="query[24].z" valueReference="71" description="query point 24, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="query[25].x" valueReference="72" description="query point 25, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="query[25].y" valueReference="73" description="query point 25, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="query[25].z" valueReference="74" description="query point 25, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="query[26].x" valueReference="75" description="query point 26, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="query[26].y" valueReference="76" description="query point 26, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="query[26].z" valueReference="77" description="query point 26, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="query[27].x" valueReference="78" description="query point 27, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="query[27].y" valueReference="79" description="query point 27, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="query[27].z" valueReference="80" description="query point 27, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="query[28].x" valueReference="81" description="query point 28, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="query[28].y" valueReference="82" description="query point 28, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="query[28].z" valueReference="83" description="query point 28, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="query[29].x" valueReference="84" description="query point 29, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="query[29].y" valueReference="85" description="query point 29, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="query[29].z" valueReference="86" description="query point 29, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="query[30].x" valueReference="87" description="query point 30, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="query[30].y" valueReference="88" description="query point 30, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="query[30].z" valueReference="89" description="query point 30, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="query[31].x" valueReference="90" description="query point 31, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="query[31].y" valueReference="91" description="query point 31, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="query[31].z" valueReference="92" description="query point 31, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="query[32].x" valueReference="93" description="query point 32, ground-frame x (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="query[32].y" valueReference="94" description="query point 32, ground-frame y (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="query[32].z" valueReference="95" description="query point 32, ground-frame z (origin at the winch, x downstream, z up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="flow[1].u" valueReference="96" description="flow velocity at query point 1, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="flow[1].v" valueReference="97" description="flow velocity at query point 1, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="flow[1].w" valueReference="98" description="flow velocity at query point 1, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="flow[2].u" valueReference="99" description="flow velocity at query point 2, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="flow[2].v" valueReference="100" description="flow velocity at query point 2, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="flow[2].w" valueReference="101" description="flow velocity at query point 2, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="flow[3].u" valueReference="102" description="flow velocity at query point 3, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="flow[3].v" valueReference="103" description="flow velocity at query point 3, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="flow[3].w" valueReference="104" description="flow velocity at query point 3, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="flow[4].u" valueReference="105" description="flow velocity at query point 4, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="flow[4].v" valueReference="106" description="flow velocity at query point 4, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="flow[4].w" valueReference="107" description="flow velocity at query point 4, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="flow[5].u" valueReference="108" description="flow velocity at query point 5, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="flow[5].v" valueReference="109" description="flow velocity at query point 5, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="flow[5].w" valueReference="110" description="flow velocity at query point 5, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="flow[6].u" valueReference="111" description="flow velocity at query point 6, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="flow[6].v" valueReference="112" description="flow velocity at query point 6, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="flow[6].w" valueReference="113" description="flow velocity at query point 6, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="flow[7].u" valueReference="114" description="flow velocity at query point 7, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="flow[7].v" valueReference="115" description="flow velocity at query point 7, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="flow[7].w" valueReference="116" description="flow velocity at query point 7, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="flow[8].u" valueReference="117" description="flow velocity at query point 8, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="flow[8].v" valueReference="118" description="flow velocity at query point 8, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="flow[8].w" valueReference="119" description="flow velocity at query point 8, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="flow[9].u" valueReference="120" description="flow velocity at query point 9, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="flow[9].v" valueReference="121" description="flow velocity at query point 9, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="flow[9].w" valueReference="122" description="flow velocity at query point 9, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="flow[10].u" valueReference="123" description="flow velocity at query point 10, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="flow[10].v" valueReference="124" description="flow velocity at query point 10, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="flow[10].w" valueReference="125" description="flow velocity at query point 10, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="flow[11].u" valueReference="126" description="flow velocity at query point 11, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="flow[11].v" valueReference="127" description="flow velocity at query point 11, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="flow[11].w" valueReference="128" description="flow velocity at query point 11, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="flow[12].u" valueReference="129" description="flow velocity at query point 12, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="flow[12].v" valueReference="130" description="flow velocity at query point 12, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="flow[12].w" valueReference="131" description="flow velocity at query point 12, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="flow[13].u" valueReference="132" description="flow velocity at query point 13, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="flow[13].v" valueReference="133" description="flow velocity at query point 13, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="flow[13].w" valueReference="134" description="flow velocity at query point 13, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="flow[14].u" valueReference="135" description="flow velocity at query point 14, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="flow[14].v" valueReference="136" description="flow velocity at query point 14, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="flow[14].w" valueReference="137" description="flow velocity at query point 14, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="flow[15].u" valueReference="138" description="flow velocity at query point 15, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="flow[15].v" valueReference="139" description="flow velocity at query point 15, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="flow[15].w" valueReference="140" description="flow velocity at query point 15, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="flow[16].u" valueReference="141" description="flow velocity at query point 16, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="flow[16].v" valueReference="142" description="flow velocity at query point 16, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="flow[16].w" valueReference="143" description="flow velocity at query point 16, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="flow[17].u" valueReference="144" description="flow velocity at query point 17, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="flow[17].v" valueReference="145" description="flow velocity at query point 17, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="flow[17].w" valueReference="146" description="flow velocity at query point 17, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="flow[18].u" valueReference="147" description="flow velocity at query point 18, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="flow[18].v" valueReference="148" description="flow velocity at query point 18, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="flow[18].w" valueReference="149" description="flow velocity at query point 18, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="flow[19].u" valueReference="150" description="flow velocity at query point 19, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="flow[19].v" valueReference="151" description="flow velocity at query point 19, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="flow[19].w" valueReference="152" description="flow velocity at query point 19, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="flow[20].u" valueReference="153" description="flow velocity at query point 20, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="flow[20].v" valueReference="154" description="flow velocity at query point 20, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="flow[20].w" valueReference="155" description="flow velocity at query point 20, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="flow[21].u" valueReference="156" description="flow velocity at query point 21, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="flow[21].v" valueReference="157" description="flow velocity at query point 21, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="flow[21].w" valueReference="158" description="flow velocity at query point 21, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="flow[22].u" valueReference="159" description="flow velocity at query point 22, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="flow[22].v" valueReference="160" description="flow velocity at query point 22, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="flow[22].w" valueReference="161" description="flow velocity at query point 22, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="flow[23].u" valueReference="162" description="flow velocity at query point 23, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="flow[23].v" valueReference="163" description="flow velocity at query point 23, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="flow[23].w" valueReference="164" description="flow velocity at query point 23, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="flow[24].u" valueReference="165" description="flow velocity at query point 24, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="flow[24].v" valueReference="166" description="flow velocity at query point 24, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="flow[24].w" valueReference="167" description="flow velocity at query point 24, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="flow[25].u" valueReference="168" description="flow velocity at query point 25, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="flow[25].v" valueReference="169" description="flow velocity at query point 25, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="flow[25].w" valueReference="170" description="flow velocity at query point 25, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="flow[26].u" valueReference="171" description="flow velocity at query point 26, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="flow[26].v" valueReference="172" description="flow velocity at query point 26, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="flow[26].w" valueReference="173" description="flow velocity at query point 26, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="flow[27].u" valueReference="174" description="flow velocity at query point 27, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="flow[27].v" valueReference="175" description="flow velocity at query point 27, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="flow[27].w" valueReference="176" description="flow velocity at query point 27, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="flow[28].u" valueReference="177" description="flow velocity at query point 28, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="flow[28].v" valueReference="178" description="flow velocity at query point 28, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="flow[28].w" valueReference="179" description="flow velocity at query point 28, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="flow[29].u" valueReference="180" description="flow velocity at query point 29, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="flow[29].v" valueReference="181" description="flow velocity at query point 29, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="flow[29].w" valueReference="182" description="flow velocity at query point 29, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="flow[30].u" valueReference="183" description="flow velocity at query point 30, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="flow[30].v" valueReference="184" description="flow velocity at query point 30, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="flow[30].w" valueReference="185" description="flow velocity at query point 30, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="flow[31].u" valueReference="186" description="flow velocity at query point 31, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="flow[31].v" valueReference="187" description="flow velocity at query point 31, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="flow[31].w" valueReference="188" description="flow velocity at query point 31, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="flow[32].u" valueReference="189" description="flow velocity at query point 32, ground-frame x component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="flow[32].v" valueReference="190" description="flow velocity at query point 32, ground-frame y component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="flow[32].w" valueReference="191" description="flow velocity at query point 32, ground-frame z component" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="profile" valueReference="192" description="low-frequency profile: `cnaps` (real CNAPS hindcast off Cape Hatteras, 2014), `adcp` (SYNTHETIC ADCP-like seabed record, see documentation), `constant`, or the path of a profile file (CSV time_s,depth_m,u_mps,v_mps; see documentation)" causality="parameter" variability="fixed" initial="exact">
      <String start="constant"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="profile.time_offset" valueReference="193" description="record time of simulation time 0 (seconds since the start of the profile data)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="profile.constant_speed" valueReference="194" description="speed of the `constant` profile, along +x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.43" min="0.0"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="profile.keep_direction" valueReference="195" description="false: the whole horizontal speed of the profile data points along +x (the paper&apos;s authors&apos; choice); true: the file&apos;s u_mps/v_mps become ground x/y" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="origin_depth" valueReference="196" description="depth of the ground-frame origin (winch) below the surface; the depth of a point is origin_depth - z (0 = surface platform; default: seabed in 200 m of water; with the constant profile it only locates the surface)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="turbulence.enabled" valueReference="197" description="high-frequency turbulence (eq. 3-13) on or off" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="turbulence.intensity" valueReference="198" description="T of eq. 7-8: sqrt(sigma_u^2 + sigma_v^2 + sigma_w^2) / U" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="turbulence.f_min" valueReference="199" description="lowest frequency of the turbulence band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="turbulence.f_max" valueReference="200" description="highest frequency of the turbulence band" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.0" min="0.0"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="turbulence.n_frequencies" valueReference="201" description="number of equal frequency bins (one spectral line at each midpoint; 4 = the authors&apos; setting)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="48" min="1" max="1000000"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="turbulence.P" valueReference="202" description="sigma_v / sigma_u (eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="turbulence.Q" valueReference="203" description="sigma_w / sigma_u (eq. 8)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1" min="0.0"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="turbulence.coherence_decay" valueReference="204" description="coherence decay constant R_c of eq. 9" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="5.0" min="0.0"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="turbulence.y_min" valueReference="205" description="inlet-plane grid: lowest ground y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-150.0"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="turbulence.y_max" valueReference="206" description="inlet-plane grid: highest ground y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="150.0"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="turbulence.z_min" valueReference="207" description="inlet-plane grid: lowest ground z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="turbulence.z_max" valueReference="208" description="inlet-plane grid: highest ground z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="turbulence.ny" valueReference="209" description="grid nodes along y" causality="parameter" variability="fixed" initial="exact">
      <Integer start="31" min="1" max="5000"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="turbulence.nz" valueReference="210" description="grid nodes along z" causality="parameter" variability="fixed" initial="exact">
      <Integer start="11" min="1" max="5000"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="turbulence.seed" valueReference="211" description="seed of the random phases (ChaCha20)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="97" dependencies="1 2 3"/>
      <Unknown index="98" dependencies="1 2 3"/>
      <Unknown index="99" dependencies="1 2 3"/>
      <Unknown index="100" dependencies="4 5 6"/>
      <Unknown index="101" dependencies="4 5 6"/>
      <Unknown index="102" dependencies="4 5 6"/>
      <Unknown index="103" dependencies="7 8 9"/>
      <Unknown index="104" dependencies="7 8 9"/>
      <Unknown index="105" dependencies="7 8 9"/>
      <Unknown index="106" dependencies="10 11 12"/>
      <Unknown index="107" dependencies="10 11 12"/>
      <Unknown index="108" dependencies="10 11 12"/>
      <Unknown index="109" dependencies="13 14 15"/>
      <Unknown index="110" dependencies="13 14 15"/>
      <Unknown index="111" dependencies="13 14 15"/>
      <Unknown index="112" dependencies="16 17 18"/>
      <Unknown index="113" dependencies="16 17 18"/>
      <Unknown index="114" dependencies="16 17 18"/>
      <Unknown index="115" dependencies="19 20 21"/>
      <Unknown index="116" dependencies="19 20 21"/>
      <Unknown index="117" dependencies="19 20 21"/>
      <Unknown index="118" dependencies="22 23 24"/>
      <Unknown index="119" dependencies="22 23 24"/>
      <Unknown index="120" dependencies="22 23 24"/>
      <Unknown index="121" dependencies="25 26 27"/>
      <Unknown index="122" dependencies="25 26 27"/>
      <Unknown index="123" dependencies="25 26 27"/>
      <Unknown index="124" dependencies="28 29 30"/>
      <Unknown index="125" dependencies="28 29 30"/>
      <Unknown index="126" dependencies="28 29 30"/>
      <Unknown index="127" dependencies="31 32 33"/>
      <Unknown index="128" dependencies="31 32 33"/>
      <Unknown index="129" dependencies="31 32 33"/>
      <Unknown index="130" dependencies="34 35 36"/>
      <Unknown index="131" dependencies="34 35 36"/>
      <Unknown index="132" dependencies="34 35 36"/>
      <Unknown index="133" dependencies="37 38 39"/>
      <Unknown index="134" dependencies="37 38 39"/>
      <Unknown index="135" dependencies="37 38 39"/>
      <Unknown index="136" dependencies="40 41 42"/>
      <Unknown index="137" dependencies="40 41 42"/>
      <Unknown index="138" dependencies="40 41 42"/>
      <Unknown index="139" dependencies="43 44 45"/>
      <Unknown index="140" dependencies="43 44 45"/>
      <Unknown index="141" dependencies="43 44 45"/>
      <Unknown index="142" dependencies="46 47 48"/>
      <Unknown index="143" dependencies="46 47 48"/>
      <Unknown index="144" dependencies="46 47 48"/>
      <Unknown index="145" dependencies="49 50 51"/>
      <Unknown index="146" dependencies="49 50 51"/>
      <Unknown index="147" dependencies="49 50 51"/>
      <Unknown index="148" dependencies="52 53 54"/>
      <Unknown index="149" dependencies="52 53 54"/>
      <Unknown index="150" dependencies="52 53 54"/>
      <Unknown index="151" dependencies="55 56 57"/>
      <Unknown index="152" dependencies="55 56 57"/>
      <Unknown index="153" dependencies="55 56 57"/>
      <Unknown index="154" dependencies="58 59 60"/>
      <Unknown index="155" dependencies="58 59 60"/>
      <Unknown index="156" dependencies="58 59 60"/>
      <Unknown index="157" dependencies="61 62 63"/>
      <Unknown index="158" dependencies="61 62 63"/>
      <Unknown index="159" dependencies="61 62 63"/>
      <Unknown index="160" dependencies="64 65 66"/>
      <Unknown index="161" dependencies="64 65 66"/>
      <Unknown index="162" dependencies="64 65 66"/>
      <Unknown index="163" dependencies="67 68 69"/>
      <Unknown index="164" dependencies="67 68 69"/>
      <Unknown index="165" dependencies="67 68 69"/>
      <Unknown index="166" dependencies="70 71 72"/>
      <Unknown index="167" dependencies="70 71 72"/>
      <Unknown index="168" dependencies="70 71 72"/>
      <Unknown index="169" dependencies="73 74 75"/>
      <Unknown index="170" dependencies="73 74 75"/>
      <Unknown index="171" dependencies="73 74 75"/>
      <Unknown index="172" dependencies="76 77 78"/>
      <Unknown index="173" dependencies="76 77 78"/>
      <Unknown index="174" dependencies="76 77 78"/>
      <Unknown index="175" dependencies="79 80 81"/>
      <Unknown index="176" dependencies="79 80 81"/>
      <Unknown index="177" dependencies="79 80 81"/>
      <Unknown index="178" dependencies="82 83 84"/>
      <Unknown index="179" dependencies="82 83 84"/>
      <Unknown index="180" dependencies="82 83 84"/>
      <Unknown index="181" dependencies="85 86 87"/>
      <Unknown index="182" dependencies="85 86 87"/>
      <Unknown index="183" dependencies="85 86 87"/>
      <Unknown index="184" dependencies="88 89 90"/>
      <Unknown index="185" dependencies="88 89 90"/>
      <Unknown index="186" dependencies="88 89 90"/>
      <Unknown index="187" dependencies="91 92 93"/>
      <Unknown index="188" dependencies="91 92 93"/>
      <Unknown index="189" dependencies="91 92 93"/>
      <Unknown index="190" dependencies="94 95 96"/>
      <Unknown index="191" dependencies="94 95 96"/>
      <Unknown index="192" dependencies="94 95 96"/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
