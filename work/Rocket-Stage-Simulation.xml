<?xml version="1.0"?>
<!--
  osk-web default input: the OpenSimKit 3.7 reference rocket upper stage (helium-pressurised
  N2O4/MMH, manual Part II) with the engine ON: ignition flows 2.995 / 4.544 kg/s, the engine
  controller ramping the valves down over 500 s, then a coast; a 1000 kg point mass in an
  inclined 600 km orbit under an 8x8 JGM3 gravity field. Stepped every 2 s, paced at
  200 ms per step (10x real time) when pacing is on; a table row every 10 steps.
  It is the reference case tests/fixtures/engine-on with these two settings changed.
-->
<OpenSimKitConfigFile version="0.5">
  <system>
    <systemDescription>
      <variable name="systemDescription" desc="Model">Rocket propulsion system</variable>
      <variable name="caseDescription" desc="Case">nominal operation</variable>
      <variable name="noteDescription" desc="Note">03.01.2011</variable>
    </systemDescription>
    <timeHandler>
      <variable name="simulatedMissionTimeString">2010-03-01T22:55:00.000+0000</variable>
      <!-- <systemTime></systemTime> -->
      <variable name="interval" unit="ms">200</variable>
      <variable name="stepSize" unit="ms">2000</variable>
    </timeHandler>
    <simulationControl>
      <variable name="debug">false</variable>
      <variable name="numMethod">SeqModSim</variable>
      <variable name="relAccuracy">0.05</variable>
      <variable name="absAccuracy">0.0</variable>
      <variable name="description"/>
    </simulationControl>
  </system>


  <models>
    <model name="00_HPBottle" class="org.opensimkit.models.rocketpropulsion.HPBottleT1">
      <variable name="description"/>
      <variable name="mass" unit="kg">28.0</variable>
      <variable name="volume" unit="m^3">.135</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">800.0</variable>
      <variable name="ptotal" unit="bar" comment="Pressure"  state="Init">280.0</variable>
      <variable name="ttotal" unit="K" comment="Temperature" state="Init">300.0</variable>
      <variable name="fluid" state="Init">Helium</variable>
    </model>

    <model name="01_HPBottle" class="org.opensimkit.models.rocketpropulsion.HPBottleT1">
      <variable name="description"/>
      <variable name="mass" unit="kg">28.0</variable>
      <variable name="volume" unit="m^3">.135</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">800.0</variable>
      <variable name="ptotal" unit="bar" comment="Pressure" state="Init">280.0</variable>
      <variable name="ttotal" unit="K" comment="Temperature" state="Init">300.0</variable>
      <variable name="fluid" state="Init">Helium</variable>
    </model>

    <model name="02_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.5</variable>
      <variable name="specificMass" unit="kg/m">.6</variable>
      <variable name="innerDiameter" unit="m">.0085</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="03_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.5</variable>
      <variable name="specificMass" unit="kg/m">.6</variable>
      <variable name="innerDiameter" unit="m">.0085</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="04_Junction" class="org.opensimkit.models.rocketpropulsion.JunctionT1">
      <variable name="description"/>
    </model>

    <model name="05_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">2.5</variable>
      <variable name="specificMass" unit="kg/m">.6</variable>
      <variable name="innerDiameter" unit="m">.0085</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="06_Filter" class="org.opensimkit.models.rocketpropulsion.FilterT1">
      <variable name="description"/>
      <variable name="length" unit="m">.1</variable>
      <variable name="specificMass" unit="kg/m">3.0</variable>
      <variable name="innerDiameter" unit="m">.04</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="referencePressureLoss" unit="bar">.4</variable>
      <variable name="referenceMassFlow" unit="kg/s">.1</variable>
      <variable name="temperature" unit="K" state="Init">300.0</variable>
    </model>

    <model name="07_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.2</variable>
      <variable name="specificMass" unit="kg/m">.6</variable>
      <variable name="innerDiameter" unit="m">.0085</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="08_PReg" class="org.opensimkit.models.rocketpropulsion.PRegT1">
      <variable name="description"/>
      <variable name="length" unit="m">.1</variable>
      <variable name="mass" unit="kg/m">2.6</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">900.0</variable>
      <variable name="pcoeff" length="4" desc="FctPOut">24.10245 .4462006 -1.84912E-3 2.580329E-6</variable>
      <variable name="temperature" unit="K" comment="tPReg" state="Init">300.0</variable>
    </model>

    <model name="09_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.5</variable>
      <variable name="specificMass" unit="kg/m">.8</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="10_Split" class="org.opensimkit.models.rocketpropulsion.SplitT1">
      <variable name="description"/>
    </model>

    <model name="11_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.2</variable>
      <variable name="specificMass" unit="kg/m">.6</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="12_PReg" class="org.opensimkit.models.rocketpropulsion.PRegT1">
      <variable name="description"/>
      <variable name="length" unit="m">.1</variable>
      <variable name="mass" unit="kg/m">2.6</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">900.0</variable>
      <variable name="pcoeff" length="4" desc="FctPOut">18.80 0.0 0.0 0.0</variable>
      <variable name="temperature" unit="K" state="Init">300.0</variable>
    </model>

    <model name="13_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.5</variable>
      <variable name="specificMass" unit="kg/m">.8</variable>
      <variable name="innerDiameter" unit="m">.018</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="14_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.0</variable>
      <variable name="specificMass" unit="kg/m">.8</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="15_PReg" class="org.opensimkit.models.rocketpropulsion.PRegT1">
      <variable name="description"/>
      <variable name="length" unit="m">.1</variable>
      <variable name="mass" unit="kg/m">2.6</variable>
      <variable name="innerDiameter" unit="m">.014</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">900.0</variable>
      <variable name="pcoeff" length="4" desc="FctPOut">17.70 0.0 0.0 0.0</variable>
      <variable name="temperature" unit="K" state="Init">300.0</variable>
    </model>

    <model name="16_Pipe" class="org.opensimkit.models.rocketpropulsion.PipeT1">
      <variable name="description"/>
      <variable name="length" unit="m">1.5</variable>
      <variable name="specificMass" unit="kg/m">.8</variable>
      <variable name="innerDiameter" unit="m">.018</variable>
      <variable name="specificHeatCapacity" unit="J/(kg*K)">500.0</variable>
      <variable name="surfaceRoughness" unit="m">1.E-6</variable>
      <variable name="temperatures" unit="K" state="Init" length="10" same="true">300.0</variable>
    </model>

    <model name="17_Tank" class="org.opensimkit.models.rocketpropulsion.TankT1">
      <variable name="description">Tank</variable>
      <variable name="VTBR" unit="m^3" desc="FuVolume">1.43</variable>
      <variable name="SPWKB" unit="J/(kg*K)" desc="FuTkSpHeatCap">900.0</variable>
      <variable name="FAWB" unit="m^2" desc="FuOutWallSfc">3.1705</variable>
      <variable name="FTWB" unit="m^2" desc="FuSepWallSfc">3.1705</variable>
      <variable name="CHARMB" unit="m" desc="for Nu and Gr Numbers" desc2="FuCharLength">.87</variable>
      <variable name="FMAWB" unit="kg/m^2" desc="FuSpecMassOutWall">10.0</variable>
      <variable name="HGBR" unit="m" desc="FuBdLevel">0.58</variable>
      <variable name="fuLevel" length="8" desc="FuLevel">4.443198E-2 1.89351 -4.598476 7.462374 -5.766856 1.688202 0.0 0.0</variable>
      <variable name="fuCOutWSfc" length="8" desc="FuCOutWSfc">-3.170696 5.466857 -2.74650E-4 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="fuCSepWSfc" length="8" desc="FuCSepWSfc">3.17 0.0 0.0 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="fuSfc" length="8" desc="FuSfc">2.670068E-2 4.108399 5.992774 -16.44046 7.087217 0.0 0.0 0.0</variable>
      <variable name="fuCOutWSfc2" length="8" desc="FuCOutWSfc2">0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="fuCSepWSfc2" length="8" desc="FuCSepWSfc2">0.0 5.466383 -2.34043E-5 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="fuSfc2" length="8" desc="FuSfc2">2.670068E-2 4.108399 5.992774 -16.44046 7.087217 0.0 0.0 0.0</variable>
      <variable name="VTOX" unit="m^3" desc="OxVolume">1.30</variable>
      <variable name="SPWKO" unit="J/(kg*K)" desc="OxTkSpHeatCap">900.0</variable>
      <variable name="FAWO" unit="m^2" desc="OxOutWallSfc">6.3410</variable>
      <variable name="FTWO" unit="m^2" desc="OxSepWallSfc">3.2798</variable>
      <variable name="CHARMO" unit="m" desc="for Nu and Gr Numbers" desc2="OxCharLength">.87</variable>
      <variable name="FMAWO" unit="kg/m^2" desc="OxSpecMassOutWall">10.0</variable>
      <variable name="HGOX" unit="m" desc="OxBdLevel">0.56</variable>
      <variable name="oxLevel" length="8" desc="OxLevel">2.698326E-2 1.661516 -2.258168 1.639969 -.3203411 0.0 0.0 0.0</variable>
      <variable name="oxCOutWSfc" length="8" desc="OxCOutWSfc">0.0 5.466371 0.0 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="oxCSepWSfc" length="8" desc="OxCSepWSfc">-3.061418 5.467036 -3.88878E-4 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="oxSfc" length="8" desc="OxSfc">1.446676E-2 5.462355 -13.01409 67.72203 -152.602 132.8362 -39.91667 0.0</variable>
      <variable name="oxCOutWSfc2" length="8" desc="OxCOutWSfc2">0.0 5.466371 0.0 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="oxCSepWSfc2" length="8" desc="OxCSepWSfc2">0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0</variable>
      <variable name="oxSfc2" length="8" desc="OxSfc2">1.446676E-2 5.462355 -13.01409 67.72203 -152.602 132.8362 -39.91667 0.0</variable>
      <variable name="FMTW" unit="kg/m^2" desc="SpecMassSepWall">7.0</variable>
      <variable name="fuel" state="Init" desc="Fuel">MON3</variable>
      <variable name="fuPressGas" state="Init" desc="FuPressGas">Helium</variable>
      <variable name="PTB" unit="bar" desc="FuPrNormal" state="Init">18.8</variable>
      <variable name="PENDBR" unit="bar" desc="FuPrBlowdEnd" state="Init">10.0</variable>
      <variable name="VANFBR" unit="m^3" desc="FuVolInit" state="Init">1.348</variable>
      <variable name="TANFBR" unit="K" desc="FuTempInit" state="Init">289.75</variable>
      <variable name="oxidizer" state="Init" desc="Oxidizer">N2O4</variable>
      <variable name="oxPressGas" state="Init" desc="OxPressGas">Helium</variable>
      <variable name="PTO" unit="bar" desc="OxPrNormal" state="Init">17.7</variable>
      <variable name="PENDOX" unit="bar" desc="OxPrBlowdEnd" state="Init">9.0</variable>
      <variable name="VANFOX" unit="m^3" desc="OxVolInit" state="Init">1.238</variable>
      <variable name="TANFOX" unit="K" desc="OxTempInit" state="Init">287.15</variable>
    </model>

    <model name="18_FluidFlowValve" class="org.opensimkit.models.rocketpropulsion.FluidFlowValve">
      <variable name="description">FuelFlowValve</variable>
      <variable name="referencePressureLoss" unit="bar">1.0</variable>
      <variable name="referenceMassFlow" unit="kg/s">10.0</variable>
    </model>

    <model name="19_FluidFlowValve" class="org.opensimkit.models.rocketpropulsion.FluidFlowValve">
      <variable name="description">OxFlowValve</variable>
      <variable name="referencePressureLoss" unit="bar">1.0</variable>
      <variable name="referenceMassFlow" unit="kg/s">10.0</variable>
    </model>

    <model name="20_Engine" class="org.opensimkit.models.rocketpropulsion.Engine">
        <variable name="description">RocketEngine</variable>
        <variable name="ingnitionFuelFlow" unit="kg/s">2.995</variable>
        <variable name="ingnitionOxidizerFlow" unit="kg/s">4.544</variable>
        <variable name="alt" unit="m">0.6e6</variable> <!-- Altitude over gnd at ingnition -->
    </model>
    
    <model name="21_EngineController" class="org.opensimkit.models.rocketpropulsion.EngineController">
        <variable name="description">EngineController</variable>
        <variable name="controlRangeMax" unit="-">1.0</variable>
        <variable name="controlRangeMin" unit="-">0.0</variable>
        <variable name="controlValue1Nom" unit="-">0.2995</variable>
        <variable name="controlValue2Nom" unit="-">0.4544</variable>
    </model>
    <model name="22_Structure" class="org.opensimkit.models.structure.ScStructure">
        <variable name="description">StructureModel</variable>
        <variable name="scMass" unit="kg">1000</variable>
        <variable name="scVelocityECI" length="3" unit="m/s">0.0 2700.0 7058.0</variable>  
        <!--Simple Equatorial V: 0.0 7557.865 0.0 -->
        <!--Simple 60deg Inclined V: 0.0 3778.932731151020 6545.303488738586 -->
        <!--FLP Equatorial V: -3764.421 -6553.660 0.000 -->
        <!--FLP Nominal V: 910.412 -470.333 7488.075 -->
        <variable name="scPositionECI" length="3" unit="m">6978137.0 0.0 0.0</variable>
        <!--Simple Equatorial r: 6978137.0 0.0 0.0 -->
        <!--Simple 60deg Inclined r: 6978137.0 0.0 0.0 -->
        <!--FLP Equatorial r: -6050959.663 3475670.172 0.000 0.0 -->
        <!--FLP Nominal r: 3202853.905 6199687.319 0.000 -->
        <variable name="xPosition" unit="km">7000.0</variable>
        <variable name="yPosition" unit="km">0.0</variable>
        <variable name="zPosition" unit="km">0.0</variable>
        <variable name="wQuat" unit="rad">0.0</variable>
        <variable name="xQuat" unit="rad">0.0</variable>
        <variable name="yQuat" unit="rad">0.0</variable>
        <variable name="zQuat" unit="rad">0.0</variable>
    </model>
    <model name="23_Environment" class="org.opensimkit.models.environment.OSKGravityModel">
        <variable name="OSKGravityModel"/>
        <variable name="description">SpaceEnvironmentModel</variable>
        <variable name="degree" unit="-">8</variable>
        <variable name="order" unit="-">8</variable> 
    </model>
  </models>

  <connections>
    <!-- Connection of left High Pressure Vessel to Pipe. -->
    <connection name="00_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="00_HPBottle" port="outputPort"/>
      <to   model="02_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of right High Pressure Vessel to Pipe. -->
    <connection name="01_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="01_HPBottle" port="outputPort"/>
      <to   model="03_Pipe"     port="inputPort"/>
    </connection>
	<!-- Left connection of Pipe to Junction. -->
    <connection name="02_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="02_Pipe"     port="outputPort"/>
      <to   model="04_Junction" port="inputPortLeft"/>
    </connection>
	<!-- Right connection of Pipe to Junction. -->
    <connection name="03_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="03_Pipe"     port="outputPort"/>
      <to   model="04_Junction" port="inputPortRight"/>
    </connection>
	<!-- Connection of Junction to Pipe. -->
    <connection name="04_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="04_Junction" port="outputPort"/>
      <to   model="05_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Filter. -->
    <connection name="05_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="05_Pipe"     port="outputPort"/>
      <to   model="06_Filter"   port="inputPort"/>
    </connection>
	<!-- Connection of Filter to Pipe. -->
    <connection name="06_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="06_Filter"   port="outputPort"/>
      <to   model="07_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Pressure Regulator. -->
    <connection name="07_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="07_Pipe"     port="outputPort"/>
      <to   model="08_PReg"     port="inputPort"/>
    </connection>
	<!-- Connection of main Pressure Regulator to Pipe. -->
    <connection name="08_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="08_PReg"     port="outputPort"/>
      <to   model="09_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Split. -->
    <connection name="09_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="09_Pipe"     port="outputPort"/>
      <to   model="10_Split"    port="inputPort"/>
    </connection>
	<!-- Connection of Split to Pipe. -->
    <connection name="10_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="10_Split"    port="outputPortLeft"/>
      <to   model="11_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Fuel Pressure Regulator. -->
    <connection name="11_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="11_Pipe"     port="outputPort"/>
      <to   model="12_PReg"     port="inputPort"/>
    </connection>
	<!-- Connection of Fuel Pressure Reg. to Pipe. -->
    <connection name="12_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="12_PReg"     port="outputPort"/>
      <to   model="13_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Fuel Tank. -->
    <connection name="13_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="13_Pipe"     port="outputPort"/>
      <to   model="17_Tank"     port="inputPortFuelPressureGas"/>
    </connection>
	<!-- Connection of Split to Pipe. -->
    <connection name="14_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="10_Split"    port="outputPortRight"/>
      <to   model="14_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Pressure Regulator. -->
    <connection name="15_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="14_Pipe"     port="outputPort"/>
      <to   model="15_PReg"     port="inputPort"/>
    </connection>
	<!-- Connection of Pressure Regulator to Pipe. -->
    <connection name="16_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="15_PReg"     port="outputPort"/>
      <to   model="16_Pipe"     port="inputPort"/>
    </connection>
	<!-- Connection of Pipe to Oxidizer Tank. -->
    <connection name="17_PureGasDat" class="org.opensimkit.ports.PureGasPort">
      <from model="16_Pipe"     port="outputPort"/>
      <to   model="17_Tank"     port="inputPortOxidizerPressureGas"/>
    </connection>
	<!-- Connection of Fuel Tank to Fluid Flow Valve. -->
    <connection name="18_PureLiquidDat" class="org.opensimkit.ports.PureLiquidPort">
      <from model="17_Tank"           port="outputPortFuel"/>
      <to   model="18_FluidFlowValve" port="inputPort"/>
    </connection>
	<!-- Connection of Fuel Control Valve to Engine. -->
    <connection name="19_PureLiquidDat" class="org.opensimkit.ports.PureLiquidPort">
      <variable name="boundaryFluid" unit="-">boundary</variable>
      <variable name="boundaryPressure" unit="-">-999999.99</variable>
      <variable name="boundaryTemperature" unit="-">-999999.99</variable>
      <variable name="boundaryMassflow" unit="kg/s">2.995</variable>
      <from model="18_FluidFlowValve" port="outputPort"/>
      <to   model="20_Engine"         port="inputPortFuel"/>
    </connection>
	<!-- Connection of Oxidizer Tank to Fluid Flow Valve. -->
    <connection name="20_PureLiquidDat" class="org.opensimkit.ports.PureLiquidPort">
      <from model="17_Tank"           port="outputPortOxidizer"/>
      <to   model="19_FluidFlowValve" port="inputPort"/>
    </connection>
        <!-- Connection of Oxidizer Control Valve to Engine. -->
    <connection name="21_PureLiquidDat" class="org.opensimkit.ports.PureLiquidPort">
      <variable name="boundaryFluid" unit="-">boundary</variable>
      <variable name="boundaryPressure" unit="-">-999999.99</variable>
      <variable name="boundaryTemperature" unit="-">-999999.99</variable>
      <variable name="boundaryMassflow" unit="kg/s">4.544</variable>
      <from model="19_FluidFlowValve" port="outputPort"/>
      <to   model="20_Engine"         port="inputPortOxidizer"/>
    </connection>
    <!-- Engine Thrust. -->
     <!-- 
    <connection name="22_Force" class="org.opensimkit.ports.ForcePort">
      <from model="20_Engine"         port="forcePort"/>
      <to   model="22_Structure"      port="forcePort"/>
    </connection>
    -->
    <!-- Fuel Flow Control. -->
    <connection name="23_Fuel_Flow_Control_Signal" class="org.opensimkit.ports.AnalogPort">
      <to   model="21_EngineController"   port="controlPort1"/>
      <from model="18_FluidFlowValve"     port="controlPort"/>
    </connection>
    <!-- Ox. Flow Control. -->
    <connection name="24_Ox_Flow_Control_Signal" class="org.opensimkit.ports.AnalogPort">
      <to   model="21_EngineController"   port="controlPort2"/>
      <from model="19_FluidFlowValve"     port="controlPort"/>
    </connection>
     <!-- 
    <connection name="25_Read_Gravity_Accel_from_Env" class="org.opensimkit.ports.AccelerationPort">
        <from model="23_Environment" port="accelerationPort"/>
        <to   model="22_Structure" port="accelerationPort"/>
    </connection>
    <connection name="26_Provide_Env_with_SCPosition" class="org.opensimkit.ports.LocationPort">
        <from model="22_Structure" port="locationPort"/>
        <to   model="23_Environment" port="locationPort"/>
    </connection>
     <connection name="27_Provide_SC_Alt_to_Engine" class="org.opensimkit.ports.DblPrecPort">
        <from model="22_Structure" port="altitudePort"/>
        <to   model="20_Engine" port="altitudePort"/>
    </connection>
     -->
  </connections>
  
  <providerSubscriberTable>
    <!-- Take care to correctly cite provider and subscriber instance and variable-->
    <!-- and for correct upper/lower case spelling. -->
    <!-- In current OSK release no typechecking of variables is yet performed. -->
    <entry name="upperStageMainEngineThrust">
      <!-- Type = double[4] -->
      <provider   model="20_Engine"  variable="thrustVector"/>
      <subscriber model="22_Structure"  variable="tVec"/>
    </entry>
    <entry name="scPositionECI">
      <!-- Type = double[3] -->
      <provider   model="22_Structure"  variable="scPositionECI"/>
      <subscriber model="23_Environment"  variable="scPositionECI"/>
    </entry>
    <entry name="altitude">
      <!-- Type = double -->
      <provider   model="22_Structure"  variable="scPosAlt"/>
      <subscriber model="20_Engine"  variable="alt"/>
    </entry>
    <entry name="gravityAcceleration">
      <!-- Type = double[4] -->
      <provider   model="23_Environment"  variable="gravAcceleration"/>
      <subscriber model="22_Structure"  variable="gravityAccel"/>
    </entry>
  </providerSubscriberTable>

  <meshes>
      <mesh name="mesh_0" level="top">
          <model>21_EngineController</model>
          <mesh>mesh_1</mesh>
          <model>22_Structure</model>
          <model>23_Environment</model>
      </mesh>
      <mesh name="mesh_1" level="sub">
          <mesh>mesh_2</mesh>
          <model>05_Pipe</model>
          <model>06_Filter</model>
          <model>07_Pipe</model>
          <model>08_PReg</model>
          <model>09_Pipe</model>
          <model>10_Split</model>
          <model>11_Pipe</model>
          <model>12_PReg</model>
          <model>13_Pipe</model>
          <model>14_Pipe</model>
          <model>15_PReg</model>
          <model>16_Pipe</model>
          <model>17_Tank</model>
          <model>18_FluidFlowValve</model>
          <model>19_FluidFlowValve</model>
          <model>20_Engine</model>
      </mesh>
      <mesh name="mesh_2" level="sub">
          <model>00_HPBottle</model>
          <model>01_HPBottle</model>
          <model>02_Pipe</model>
          <model>03_Pipe</model>
          <model>04_Junction</model>
      </mesh>
  </meshes>

  <!-- end: mission time [s] at which the table stops (manual §8.7); 1.0E9 logs the whole run. Plots and telemetry are not limited by it. -->
  <logOutput start="0.0" end="1.0E9" factor="10" delimiter="\t">
    <entry model="timeHandler" variable="simulatedMissionTime" header="Mission Time" format="%1$tFT%1$tH:%1$tM:%1$tS.%1$tL"/>
    <entry model="00_HPBottle" variable="ptotal" format="%6.6f"/>
    <entry model="01_HPBottle" variable="ptotal" format="%6.6f"/>
    <entry model="00_HPBottle" variable="mftotal" format="%6.6f"/>
    <entry model="01_HPBottle" variable="mftotal" format="%6.6f"/>
    <entry model="17_Tank" variable="mfinFPG" format="%6.6f"/>
    <entry model="17_Tank" variable="mfinOPG" format="%6.6f"/>
    <entry model="17_Tank" variable="mfoutFuel" format="%6.6f"/>
    <entry model="17_Tank" variable="mfoutOxidizer" format="%6.6f"/>
    <entry model="18_FluidFlowValve" variable="controlValue" format="%6.6f"/>
    <entry model="18_FluidFlowValve" variable="mfin" format="%6.6f"/>
    <entry model="19_FluidFlowValve" variable="controlValue" format="%6.6f"/>
    <entry model="19_FluidFlowValve" variable="mfin" format="%6.6f"/>
    <entry model="00_HPBottle" variable="ttotal" format="%6.6f"/>
    <entry model="01_HPBottle" variable="ttotal" format="%6.6f"/>
    <entry model="00_HPBottle" variable="mtotal" format="%6.6f"/>
    <entry model="01_HPBottle" variable="mtotal" format="%6.6f"/>
    <entry model="17_Tank" variable="PFuT" format="%6.6f"/>
    <entry model="17_Tank" variable="tGFuT" format="%6.6f"/>
    <entry model="17_Tank" variable="tLFuT" format="%6.6f"/>
    <entry model="17_Tank" variable="poxt" format="%6.6f"/>
    <entry model="17_Tank" variable="tGOxT" format="%6.6f"/>
    <entry model="17_Tank" variable="tLOxT" format="%6.6f"/>
    <entry model="17_Tank" variable="pinFPG" format="%6.6f"/>
    <entry model="17_Tank" variable="tinFPG" format="%6.6f"/>
    <entry model="17_Tank" variable="pinOPG" format="%6.6f"/>
    <entry model="17_Tank" variable="tinOPG" format="%6.6f"/>
    <entry model="17_Tank" variable="poutFuel" format="%6.6f"/>
    <entry model="17_Tank" variable="toutFuel" format="%6.6f"/>
    <entry model="17_Tank" variable="poutOxidizer" format="%6.6f"/>
    <entry model="17_Tank" variable="toutOxidizer" format="%6.6f"/>
    <entry model="13_Pipe" variable="tout" format="%6.6f"/>
    <entry model="16_Pipe" variable="tout" format="%6.6f"/>
    <entry model="16_Pipe" variable="pout" format="%6.6f"/>
    <entry model="16_Pipe" variable="mfin" format="%6.6f"/>
    <entry model="20_Engine" variable="pc" format="%6.6f"/>
    <entry model="20_Engine" variable="ISP" format="%6.6f"/>
    <entry model="20_Engine" variable="thrust" format="%6.6f"/>
    <entry model="20_Engine" variable="alt" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelocityX" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelocityY" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelocityZ" format="%6.6f"/>
    <entry model="22_Structure" variable="scPositionX" format="%6.6f"/>
    <entry model="22_Structure" variable="scPositionY" format="%6.6f"/>
    <entry model="22_Structure" variable="scPositionZ" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosX_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosY_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosZ_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelX_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelY_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scVelZ_ECEF" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosLat" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosLon" format="%6.6f"/>
    <entry model="22_Structure" variable="scPosAlt" format="%6.6f"/>
 </logOutput>

</OpenSimKitConfigFile>
