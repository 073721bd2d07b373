<?xml version="1.0" encoding="UTF-8"?>
<ipxact:component xmlns:ipxact="http://www.accellera.org/XMLSchema/IPXACT/1685-2014" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:schemaLocation="http://www.accellera.org/XMLSchema/IPXACT/1685-2014 http://www.accellera.org/XMLSchema/IPXACT/1685-2014/index.xsd">
  <ipxact:vendor>ikcordic</ipxact:vendor>
  <ipxact:library>ikcordic</ipxact:library>
  <ipxact:name>ikcordic_axil</ipxact:name>
  <ipxact:version>0.1.0</ipxact:version>
  <ipxact:busInterfaces>
    <ipxact:busInterface>
      <ipxact:name>s_axil</ipxact:name>
      <ipxact:description>the co-processor's registers, one per 32-bit word; byte addresses, the two low bits ignored</ipxact:description>
      <ipxact:busType vendor="amba.com" library="AMBA4" name="AXI4-Lite" version="r0p0_0" />
      <ipxact:abstractionTypes>
        <ipxact:abstractionType>
          <ipxact:abstractionRef vendor="amba.com" library="AMBA4" name="AXI4-Lite_rtl" version="r0p0_0" />
          <ipxact:portMaps>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>AWPROT</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_awprot</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>AWVALID</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_awvalid</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>WDATA</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_wdata</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>WSTRB</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_wstrb</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>WVALID</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_wvalid</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>BREADY</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_bready</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>ARADDR</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_araddr</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>ARPROT</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_arprot</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>ARVALID</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_arvalid</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>RREADY</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_rready</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>ACLK</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>clk</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>AWREADY</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_awready</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>WREADY</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_wready</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>BRESP</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_bresp</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>BVALID</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_bvalid</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>ARREADY</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_arready</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>RDATA</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_rdata</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>RRESP</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_rresp</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>RVALID</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_rvalid</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
            <ipxact:portMap>
              <ipxact:logicalPort>
                <ipxact:name>AWADDR</ipxact:name>
              </ipxact:logicalPort>
              <ipxact:physicalPort>
                <ipxact:name>s_axil_awaddr</ipxact:name>
              </ipxact:physicalPort>
            </ipxact:portMap>
          </ipxact:portMaps>
        </ipxact:abstractionType>
      </ipxact:abstractionTypes>
      <ipxact:slave>
        <ipxact:memoryMapRef memoryMapRef="registers" />
      </ipxact:slave>
    </ipxact:busInterface>
  </ipxact:busInterfaces>
  <ipxact:memoryMaps>
    <ipxact:memoryMap>
      <ipxact:name>registers</ipxact:name>
      <ipxact:addressBlock>
        <ipxact:name>registers</ipxact:name>
        <ipxact:description>Q3.12 registers; register word address a is at byte address 4 a, a float window at native address a at byte address 4 bus32_word(a) (ikcordic.coproc.regmap)</ipxact:description>
        <ipxact:baseAddress>0</ipxact:baseAddress>
        <ipxact:range>'h1000</ipxact:range>
        <ipxact:width>32</ipxact:width>
        <ipxact:usage>register</ipxact:usage>
        <ipxact:register>
          <ipxact:name>ID</ipxact:name>
          <ipxact:description>0x1C0D [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'h0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>0x1C0D</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h1C0D</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VERSION</ipxact:name>
          <ipxact:description>generator version, major &lt;&lt; 8 | minor [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'h4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>generator version, major &lt;&lt; 8 | minor</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h1</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CONFIG</ipxact:name>
          <ipxact:description>width &lt;&lt; 8 | frac of the fixed-point format [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'h8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>width &lt;&lt; 8 | frac of the fixed-point format</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h100C</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>ROBOT_CRC</ipxact:name>
          <ipxact:description>checksum of the robot constants built in (0xF3AD) [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'hC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>checksum of the robot constants built in (0xF3AD)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'hF3AD</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CONTROL</ipxact:name>
          <ipxact:description>START, CLEAR (write 1); reads as 0 [wo, bits]</ipxact:description>
          <ipxact:addressOffset>'h10</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>START</ipxact:name>
            <ipxact:description>start a computation on the pose and current joints written so far</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>write-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>CLEAR</ipxact:name>
            <ipxact:description>clear STATUS.BUS_ERR and STATUS.TRACE_PARITY</ipxact:description>
            <ipxact:bitOffset>1</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>write-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>STATUS</ipxact:name>
          <ipxact:description>BUSY, DONE, ERR, flags (see below) [ro, bits]</ipxact:description>
          <ipxact:addressOffset>'h14</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>BUSY</ipxact:name>
            <ipxact:description>a computation is running (Start .. End/Err; with the check, to CHECKED or Err)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>DONE</ipxact:name>
            <ipxact:description>the last computation ended normally (mirrors the End line)</ipxact:description>
            <ipxact:bitOffset>1</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>ERR</ipxact:name>
            <ipxact:description>the last computation ended with an error (mirrors the Err line); see ERR_CODE</ipxact:description>
            <ipxact:bitOffset>2</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SHOULDER_SINGULAR</ipxact:name>
            <ipxact:description>wrist centre on the base axis: theta1 kept at the current value</ipxact:description>
            <ipxact:bitOffset>3</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>WRIST_SINGULAR</ipxact:name>
            <ipxact:description>sin(theta5) ~ 0: theta4 kept at the current value</ipxact:description>
            <ipxact:bitOffset>4</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>UNREACHABLE</ipxact:name>
            <ipxact:description>the pose is out of reach: no joints written</ipxact:description>
            <ipxact:bitOffset>5</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>INVALID</ipxact:name>
            <ipxact:description>the rotation part is not a rotation (|n.n-1|, |o.o-1|, |n.o| or a component of |a - n x o| above the pose-check tolerance, 4 LSB): Err, no joints written</ipxact:description>
            <ipxact:bitOffset>6</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>BUS_ERR</ipxact:name>
            <ipxact:description>sticky: a bus access the map refuses (read of an undefined or write-only address, write to a read-only or undefined one, a write with missing byte lanes on AXI4-Lite/Wishbone) or Start while busy; cleared by CONTROL.CLEAR</ipxact:description>
            <ipxact:bitOffset>7</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>OUT_OF_LIMITS</ipxact:name>
            <ipxact:description>every branch violates the joint limits: Err, no joints written</ipxact:description>
            <ipxact:bitOffset>8</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>INPUT_REFUSED</ipxact:name>
            <ipxact:description>an input holds a value a float window refused (NaN, infinity, beyond the format): Err a cycle after Start, ERR_CODE 0x020 + the input's index, nothing computed, no joints written</ipxact:description>
            <ipxact:bitOffset>9</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>CHECKED</ipxact:name>
            <ipxact:description>the joints of the last computation are checked (a co-processor built with the check, CONFIG bit 15: it computed them a second time, from the inputs it latched, and got the same bits, and their forward kinematics is within its bound of the pose); until then, and if the check fails (Err, ERR_CODE CHECK_MISMATCH or FK_RESIDUAL, DONE cleared), a result is not checked</ipxact:description>
            <ipxact:bitOffset>10</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>FK_RESIDUAL</ipxact:name>
            <ipxact:description>the check's forward kinematics of the joints is off the pose by more than its bound (a co-processor built with the check): Err, ERR_CODE FK_RESIDUAL, DONE cleared; the joints and the residuals (VALUE_FK_E_*) stay readable</ipxact:description>
            <ipxact:bitOffset>11</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>TRACE_PARITY</ipxact:name>
            <ipxact:description>sticky: a read of VALUE_*, TERM_* or SOL_B* (the trace RAM, whose words carry a parity bit) found a flipped bit: that value is not to be trusted (the JOINT_Q* registers are not in the trace); cleared by CONTROL.CLEAR</ipxact:description>
            <ipxact:bitOffset>12</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>ERR_CODE</ipxact:name>
          <ipxact:description>why ERR was set (see below) [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'h18</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>why ERR was set (see below)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
            <ipxact:enumeratedValues>
              <ipxact:enumeratedValue>
                <ipxact:name>NONE</ipxact:name>
                <ipxact:description>none</ipxact:description>
                <ipxact:value>0</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>UNREACHABLE</ipxact:name>
                <ipxact:description>unreachable pose</ipxact:description>
                <ipxact:value>1</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>INTERNAL</ipxact:name>
                <ipxact:description>internal: core result out of step</ipxact:description>
                <ipxact:value>2</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>INVALID</ipxact:name>
                <ipxact:description>invalid pose</ipxact:description>
                <ipxact:value>3</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>OUT_OF_LIMITS</ipxact:name>
                <ipxact:description>out of limits: no branch inside the joint limits</ipxact:description>
                <ipxact:value>4</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>UCODE_PARITY</ipxact:name>
                <ipxact:description>microcode parity: a word the CM read (ROM or its register) has a flipped bit; no joints written</ipxact:description>
                <ipxact:value>5</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>FILE_PARITY</ipxact:name>
                <ipxact:description>register-file parity: a register the computation read (an operand, a chosen joint, a flag) has a flipped bit; no joints written</ipxact:description>
                <ipxact:value>6</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>CHECK_MISMATCH</ipxact:name>
                <ipxact:description>check failed: the second computation of the same inputs (co-processor with the check) gave other joints, another branch or an error: the joints are not valid, DONE cleared</ipxact:description>
                <ipxact:value>7</ipxact:value>
              </ipxact:enumeratedValue>
              <ipxact:enumeratedValue>
                <ipxact:name>FK_RESIDUAL</ipxact:name>
                <ipxact:description>check failed: the forward kinematics of the joints is off the commanded pose by more than the bound the accuracy contract allows (co-processor with the check; residuals in VALUE_FK_E_*): the joints are not valid, DONE cleared</ipxact:description>
                <ipxact:value>8</ipxact:value>
              </ipxact:enumeratedValue>
            </ipxact:enumeratedValues>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CYCLES</ipxact:name>
          <ipxact:description>clock cycles from Start to End/Err [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'h1C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>clock cycles from Start to End/Err</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>IRQ_ENABLE</ipxact:name>
          <ipxact:description>DONE, ERR: which pending events raise irq [rw, bits]</ipxact:description>
          <ipxact:addressOffset>'h20</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>DONE</ipxact:name>
            <ipxact:description>a computation ended normally (End rose)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>ERR</ipxact:name>
            <ipxact:description>a computation ended with an error (Err rose)</ipxact:description>
            <ipxact:bitOffset>1</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>CHECKED</ipxact:name>
            <ipxact:description>a computation's joints were checked (STATUS.CHECKED rose)</ipxact:description>
            <ipxact:bitOffset>2</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>IRQ_PENDING</ipxact:name>
          <ipxact:description>DONE, ERR events since last cleared; write 1 to clear (see below) [rw1c, bits]</ipxact:description>
          <ipxact:addressOffset>'h24</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>DONE</ipxact:name>
            <ipxact:description>a computation ended normally (End rose)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
            <ipxact:modifiedWriteValue>oneToClear</ipxact:modifiedWriteValue>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>ERR</ipxact:name>
            <ipxact:description>a computation ended with an error (Err rose)</ipxact:description>
            <ipxact:bitOffset>1</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
            <ipxact:modifiedWriteValue>oneToClear</ipxact:modifiedWriteValue>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>CHECKED</ipxact:name>
            <ipxact:description>a computation's joints were checked (STATUS.CHECKED rose)</ipxact:description>
            <ipxact:bitOffset>2</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>1</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
            <ipxact:modifiedWriteValue>oneToClear</ipxact:modifiedWriteValue>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_CHOSEN</ipxact:name>
          <ipxact:description>the branch JOINT_Qn are (0..7, b = 4 shoulder + 2 elbow + wrist: see SOL_B*); updated only at End [ro, uint16]</ipxact:description>
          <ipxact:addressOffset>'hD8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>the branch JOINT_Qn are (0..7, b = 4 shoulder + 2 elbow + wrist: see SOL_B*); updated only at End</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_VALID</ipxact:name>
          <ipxact:description>bit b: branch b is a solution (inside the joint limits); updated only at End [ro, bits]</ipxact:description>
          <ipxact:addressOffset>'hDC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>BRANCH</ipxact:name>
            <ipxact:description>bit b: branch b (b = 4 shoulder + 2 elbow + wrist)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>8</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_SINGULAR</ipxact:name>
          <ipxact:description>bit b: branch b's wrist is singular (sin theta5 ~ 0; the shoulder's is STATUS.SHOULDER_SINGULAR, for every branch); updated only at End [ro, bits]</ipxact:description>
          <ipxact:addressOffset>'hE0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>BRANCH</ipxact:name>
            <ipxact:description>bit b: branch b (b = 4 shoulder + 2 elbow + wrist)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>8</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_LIMITS</ipxact:name>
          <ipxact:description>bit b: branch b violates a joint limit; updated only at End [ro, bits]</ipxact:description>
          <ipxact:addressOffset>'hE4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>BRANCH</ipxact:name>
            <ipxact:description>bit b: branch b (b = 4 shoulder + 2 elbow + wrist)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>8</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_PX</ipxact:name>
          <ipxact:description>pose px (metres), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h40</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_PY</ipxact:name>
          <ipxact:description>pose py (metres), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h44</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_PZ</ipxact:name>
          <ipxact:description>pose pz (metres), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h48</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_NX</ipxact:name>
          <ipxact:description>pose nx (unit vector n), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_NY</ipxact:name>
          <ipxact:description>pose ny (unit vector n), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h50</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_NZ</ipxact:name>
          <ipxact:description>pose nz (unit vector n), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h54</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_OX</ipxact:name>
          <ipxact:description>pose ox (unit vector o), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h58</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_OY</ipxact:name>
          <ipxact:description>pose oy (unit vector o), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_OZ</ipxact:name>
          <ipxact:description>pose oz (unit vector o), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h60</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_AX</ipxact:name>
          <ipxact:description>pose ax (unit vector a), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h64</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_AY</ipxact:name>
          <ipxact:description>pose ay (unit vector a), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h68</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>POSE_AZ</ipxact:name>
          <ipxact:description>pose az (unit vector a), latched at Start [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q1</ipxact:name>
          <ipxact:description>current joint 1 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h70</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q2</ipxact:name>
          <ipxact:description>current joint 2 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h74</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q3</ipxact:name>
          <ipxact:description>current joint 3 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h78</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q4</ipxact:name>
          <ipxact:description>current joint 4 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h7C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q5</ipxact:name>
          <ipxact:description>current joint 5 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h80</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>CURRENT_Q6</ipxact:name>
          <ipxact:description>current joint 6 (rad, modulo 2 pi), latched at Start; the branch nearest it is chosen [rw, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h84</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q1</ipxact:name>
          <ipxact:description>solution joint 1 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hC0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q2</ipxact:name>
          <ipxact:description>solution joint 2 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hC4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q3</ipxact:name>
          <ipxact:description>solution joint 3 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hC8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q4</ipxact:name>
          <ipxact:description>solution joint 4 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hCC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q5</ipxact:name>
          <ipxact:description>solution joint 5 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hD0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>JOINT_Q6</ipxact:name>
          <ipxact:description>solution joint 6 (rad); updated only at End [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'hD4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q1</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 1 (rad; = VALUE_THETA1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h140</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q2</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 2 (rad; = VALUE_THETA2, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h144</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q3</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 3 (rad; = VALUE_THETA3, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h148</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q4</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 4 (rad; = VALUE_THETA4, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h14C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q5</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 5 (rad; = VALUE_THETA5, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h150</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B0_Q6</ipxact:name>
          <ipxact:description>branch 0 (s0e0w0) joint 6 (rad; = VALUE_THETA6, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h154</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q1</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 1 (rad; = VALUE_THETA1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h160</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q2</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 2 (rad; = VALUE_THETA2, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h164</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q3</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 3 (rad; = VALUE_THETA3, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h168</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q4</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 4 (rad; = VALUE_THETA4_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h16C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q5</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 5 (rad; = VALUE_THETA5_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h170</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B1_Q6</ipxact:name>
          <ipxact:description>branch 1 (s0e0w1) joint 6 (rad; = VALUE_THETA6_W, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h174</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q1</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 1 (rad; = VALUE_THETA1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h180</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q2</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 2 (rad; = VALUE_THETA2_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h184</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q3</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 3 (rad; = VALUE_THETA3_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h188</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q4</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 4 (rad; = VALUE_THETA4_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h18C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q5</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 5 (rad; = VALUE_THETA5_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h190</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B2_Q6</ipxact:name>
          <ipxact:description>branch 2 (s0e1w0) joint 6 (rad; = VALUE_THETA6_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h194</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q1</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 1 (rad; = VALUE_THETA1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1A0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q2</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 2 (rad; = VALUE_THETA2_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1A4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q3</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 3 (rad; = VALUE_THETA3_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1A8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q4</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 4 (rad; = VALUE_THETA4_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1AC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q5</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 5 (rad; = VALUE_THETA5_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1B0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B3_Q6</ipxact:name>
          <ipxact:description>branch 3 (s0e1w1) joint 6 (rad; = VALUE_THETA6_W_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1B4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q1</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 1 (rad; = VALUE_THETA1_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1C0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q2</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 2 (rad; = VALUE_THETA2_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1C4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q3</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 3 (rad; = VALUE_THETA3, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1C8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q4</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 4 (rad; = VALUE_THETA4_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1CC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q5</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 5 (rad; = VALUE_THETA5_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1D0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B4_Q6</ipxact:name>
          <ipxact:description>branch 4 (s1e0w0) joint 6 (rad; = VALUE_THETA6_S_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1D4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q1</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 1 (rad; = VALUE_THETA1_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1E0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q2</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 2 (rad; = VALUE_THETA2_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1E4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q3</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 3 (rad; = VALUE_THETA3, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1E8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q4</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 4 (rad; = VALUE_THETA4_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1EC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q5</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 5 (rad; = VALUE_THETA5_FLIP_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1F0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B5_Q6</ipxact:name>
          <ipxact:description>branch 5 (s1e0w1) joint 6 (rad; = VALUE_THETA6_SW_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h1F4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q1</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 1 (rad; = VALUE_THETA1_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h200</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q2</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 2 (rad; = VALUE_THETA2_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h204</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q3</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 3 (rad; = VALUE_THETA3_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h208</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q4</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 4 (rad; = VALUE_THETA4_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h20C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q5</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 5 (rad; = VALUE_THETA5, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h210</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B6_Q6</ipxact:name>
          <ipxact:description>branch 6 (s1e1w0) joint 6 (rad; = VALUE_THETA6_S, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h214</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q1</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 1 (rad; = VALUE_THETA1_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h220</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q2</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 2 (rad; = VALUE_THETA2_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h224</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q3</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 3 (rad; = VALUE_THETA3_E1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h228</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q4</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 4 (rad; = VALUE_THETA4, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h22C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q5</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 5 (rad; = VALUE_THETA5_FLIP, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h230</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>SOL_B7_Q6</ipxact:name>
          <ipxact:description>branch 7 (s1e1w1) joint 6 (rad; = VALUE_THETA6_SW, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h234</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_PWX</ipxact:name>
          <ipxact:description>pwx of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_PWX, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h100</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_PWY</ipxact:name>
          <ipxact:description>pwy of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_PWY, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h104</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_PWZ</ipxact:name>
          <ipxact:description>pwz of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_PWZ, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h108</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H1</ipxact:name>
          <ipxact:description>H1 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H1, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h10C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H2</ipxact:name>
          <ipxact:description>H2 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H2, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h110</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H3</ipxact:name>
          <ipxact:description>H3 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H3, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h114</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H4</ipxact:name>
          <ipxact:description>H4 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_RHO, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h118</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H5</ipxact:name>
          <ipxact:description>H5 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H5, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h11C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H6</ipxact:name>
          <ipxact:description>H6 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H6, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h120</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H7</ipxact:name>
          <ipxact:description>H7 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H7, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h124</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>TERM_H8</ipxact:name>
          <ipxact:description>H8 of branch 0 (shoulder 0, elbow 0) of the last computation (debug; = VALUE_H8, read from the trace RAM) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h128</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PX</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h400</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PY</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h404</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PZ</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h408</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NX</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h40C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NY</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h410</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NZ</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h414</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OX</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h418</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OY</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h41C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OZ</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h420</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AX</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h424</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AY</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h428</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AZ</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h42C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR1</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h430</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR2</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h434</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR3</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h438</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR4</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h43C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR5</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h440</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR6</ipxact:name>
          <ipxact:description>input as latched at Start (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h444</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_ZERO</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h448</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_ONE</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h44C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_L1</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h450</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_L4</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h454</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_L2SQ_PLUS_L3SQ</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h458</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_TWO_L2_L3</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h45C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_L2</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h460</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_L3_OVER_TWO_L2L3</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h464</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_L3_OVER_TWO_L2L3</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h468</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PI</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h46C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_SHOULDER_TOL</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h470</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_TOL</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h474</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_ORTHO_TOL</ipxact:name>
          <ipxact:description>constant (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h478</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PWY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h47C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PWX</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h480</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PWZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h484</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR1_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h488</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MAY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h48C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H1_Y</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h490</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MNY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h494</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_L1_MINUS_PWZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h498</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MOY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h49C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NN_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4A0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H1_XY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4A4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4A8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4AC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AX_1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4B0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NN_YZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4B4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4B8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO_YZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4BC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO_YZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4C0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR4_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4C4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4C8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H2</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4CC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4D0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4D4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MNZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4D8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NN_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4DC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AX</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4E0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4E4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AY_1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4E8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_RHO</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4EC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PHI1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4F0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4F4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NN_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4F8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MNX</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h4FC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h500</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AY</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h504</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_SHOULDER_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h508</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AZ_1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h50C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h510</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_OO_FOLD</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h514</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AX_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h518</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h51C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AZ</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h520</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AY_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h524</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_NO_FOLD</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h528</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_C3</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h52C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AX_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h530</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR5_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h534</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AZ_ABS</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h538</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AY_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h53C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR2_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h540</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H3</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h544</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H3</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h548</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AX_FOLD</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h54C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR3_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h550</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CUR6_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h554</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H3_G</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h558</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H3_H4</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h55C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H3_H4_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h560</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H3_G_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h564</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA1_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h568</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H6</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h56C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H5</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h570</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H5_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h574</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H6_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h578</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AY_FOLD</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h57C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H6</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h580</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H5</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h584</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H5_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h588</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_A1X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h58C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AB_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h590</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_H6_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h594</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H7</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h598</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NB_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h59C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_CHK_AZ_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5A0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_O1X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5A4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OB_Z</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5A8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_CUR5_WRAPPED</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5AC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5B0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA3</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5B4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA1_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5B8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_POSE_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5BC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA3_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5C0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA3</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5C4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA3_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5C8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA2</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5CC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA2_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5D0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PSI</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5D4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA2_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5D8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PSI_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5DC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA2_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5E0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA2</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5E4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA2_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5E8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA2_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5EC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA2_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5F0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AB_X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5F4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AB_Y</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5F8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H8</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h5FC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NB_Y</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h600</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AB_X_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h604</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_AB_Y_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h608</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OB_X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h60C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OB_Y</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h610</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_H8_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h614</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_NB_Y_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h618</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OB_X_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h61C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_OB_Y_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h620</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_AB_X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h624</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_SING_N</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h628</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_AB_X_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h62C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_OB_X</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h630</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_SING_N_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h634</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_OB_X_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h638</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_OB_Y</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h63C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_MINUS_OB_Y_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h640</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_S5_MAG</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h644</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PHI4</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h648</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_S5_MAG_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h64C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PHI4_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h650</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_SUM</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h654</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_SUM_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h658</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_MARGIN</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h65C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_VEC</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h660</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PHI4_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h664</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_VEC_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h668</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_MARGIN_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h66C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_REST</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h670</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_PHI4_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h674</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_WRIST_REST_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h678</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_VEC_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h67C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_VEC_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h680</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SING</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h684</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA4</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h688</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SING_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h68C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA4_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h690</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA4_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h694</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SING_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h698</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h69C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SING_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6A0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_W</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6A4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA4_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6A8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_S</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6AC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SW</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6B0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6B4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_W_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6B8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA5</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6BC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_S_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6C0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA6_SW_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6C4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA5_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6C8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA4</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6CC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6D0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA4_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6D4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA5_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6D8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA5</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6DC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_THETA5_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6E0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA5_FLIP</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6E4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_W</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6E8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA4_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6EC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA5_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6F0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6F4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA4_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6F8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA5_FLIP_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h6FC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_W_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h700</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_S_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h704</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_SW_E1</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h708</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_S</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h70C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>VALUE_D_THETA6_SW</ipxact:name>
          <ipxact:description>data-flow value, from the trace RAM (rows in the order the CM writes them) (debug) [ro, Q3.12]</ipxact:description>
          <ipxact:addressOffset>'h710</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>Q3.12 code: two's complement, 12 fraction bits</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
          <ipxact:field>
            <ipxact:name>SEXT</ipxact:name>
            <ipxact:description>the sign of VALUE, repeated (reads only; writes ignore it)</ipxact:description>
            <ipxact:bitOffset>16</ipxact:bitOffset>
            <ipxact:bitWidth>16</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_PX</ipxact:name>
          <ipxact:description>POSE_PX as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h800</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_PX. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_PX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PX keeps its value and a Start ends with ERR, ERR_CODE 0x020 (INPUT_ERR_BASE + 0), until POSE_PX is written again (directly or through a window). A read converts POSE_PX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_PY</ipxact:name>
          <ipxact:description>POSE_PY as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h808</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_PY. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_PY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PY keeps its value and a Start ends with ERR, ERR_CODE 0x021 (INPUT_ERR_BASE + 1), until POSE_PY is written again (directly or through a window). A read converts POSE_PY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_PZ</ipxact:name>
          <ipxact:description>POSE_PZ as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h810</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_PZ. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_PZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PZ keeps its value and a Start ends with ERR, ERR_CODE 0x022 (INPUT_ERR_BASE + 2), until POSE_PZ is written again (directly or through a window). A read converts POSE_PZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_NX</ipxact:name>
          <ipxact:description>POSE_NX as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h818</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_NX. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_NX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NX keeps its value and a Start ends with ERR, ERR_CODE 0x023 (INPUT_ERR_BASE + 3), until POSE_NX is written again (directly or through a window). A read converts POSE_NX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_NY</ipxact:name>
          <ipxact:description>POSE_NY as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h820</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_NY. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_NY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NY keeps its value and a Start ends with ERR, ERR_CODE 0x024 (INPUT_ERR_BASE + 4), until POSE_NY is written again (directly or through a window). A read converts POSE_NY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_NZ</ipxact:name>
          <ipxact:description>POSE_NZ as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h828</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_NZ. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_NZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NZ keeps its value and a Start ends with ERR, ERR_CODE 0x025 (INPUT_ERR_BASE + 5), until POSE_NZ is written again (directly or through a window). A read converts POSE_NZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_OX</ipxact:name>
          <ipxact:description>POSE_OX as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h830</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_OX. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_OX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OX keeps its value and a Start ends with ERR, ERR_CODE 0x026 (INPUT_ERR_BASE + 6), until POSE_OX is written again (directly or through a window). A read converts POSE_OX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_OY</ipxact:name>
          <ipxact:description>POSE_OY as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h838</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_OY. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_OY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OY keeps its value and a Start ends with ERR, ERR_CODE 0x027 (INPUT_ERR_BASE + 7), until POSE_OY is written again (directly or through a window). A read converts POSE_OY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_OZ</ipxact:name>
          <ipxact:description>POSE_OZ as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h840</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_OZ. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_OZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OZ keeps its value and a Start ends with ERR, ERR_CODE 0x028 (INPUT_ERR_BASE + 8), until POSE_OZ is written again (directly or through a window). A read converts POSE_OZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_AX</ipxact:name>
          <ipxact:description>POSE_AX as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h848</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_AX. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_AX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AX keeps its value and a Start ends with ERR, ERR_CODE 0x029 (INPUT_ERR_BASE + 9), until POSE_AX is written again (directly or through a window). A read converts POSE_AX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_AY</ipxact:name>
          <ipxact:description>POSE_AY as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h850</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_AY. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_AY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AY keeps its value and a Start ends with ERR, ERR_CODE 0x02A (INPUT_ERR_BASE + 10), until POSE_AY is written again (directly or through a window). A read converts POSE_AY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_POSE_AZ</ipxact:name>
          <ipxact:description>POSE_AZ as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h858</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of POSE_AZ. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into POSE_AZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AZ keeps its value and a Start ends with ERR, ERR_CODE 0x02B (INPUT_ERR_BASE + 11), until POSE_AZ is written again (directly or through a window). A read converts POSE_AZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q1</ipxact:name>
          <ipxact:description>CURRENT_Q1 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h860</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q1. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q1. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q1 keeps its value and a Start ends with ERR, ERR_CODE 0x02C (INPUT_ERR_BASE + 12), until CURRENT_Q1 is written again (directly or through a window). A read converts CURRENT_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q2</ipxact:name>
          <ipxact:description>CURRENT_Q2 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h868</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q2. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q2. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q2 keeps its value and a Start ends with ERR, ERR_CODE 0x02D (INPUT_ERR_BASE + 13), until CURRENT_Q2 is written again (directly or through a window). A read converts CURRENT_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q3</ipxact:name>
          <ipxact:description>CURRENT_Q3 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h870</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q3. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q3. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q3 keeps its value and a Start ends with ERR, ERR_CODE 0x02E (INPUT_ERR_BASE + 14), until CURRENT_Q3 is written again (directly or through a window). A read converts CURRENT_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q4</ipxact:name>
          <ipxact:description>CURRENT_Q4 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h878</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q4. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q4. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q4 keeps its value and a Start ends with ERR, ERR_CODE 0x02F (INPUT_ERR_BASE + 15), until CURRENT_Q4 is written again (directly or through a window). A read converts CURRENT_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q5</ipxact:name>
          <ipxact:description>CURRENT_Q5 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h880</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q5. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q5. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q5 keeps its value and a Start ends with ERR, ERR_CODE 0x030 (INPUT_ERR_BASE + 16), until CURRENT_Q5 is written again (directly or through a window). A read converts CURRENT_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_CURRENT_Q6</ipxact:name>
          <ipxact:description>CURRENT_Q6 as binary64, converted in hardware [rw, binary64]</ipxact:description>
          <ipxact:addressOffset>'h888</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of CURRENT_Q6. Written as its 2 words (32 bits each) in order, least significant first, each after the one before (out of order: BUS_ERR, nothing converted); the last one's write converts the pattern into CURRENT_Q6. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q6 keeps its value and a Start ends with ERR, ERR_CODE 0x031 (INPUT_ERR_BASE + 17), until CURRENT_Q6 is written again (directly or through a window). A read converts CURRENT_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q1</ipxact:name>
          <ipxact:description>JOINT_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h890</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q1, read-only: a read converts JOINT_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q2</ipxact:name>
          <ipxact:description>JOINT_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h898</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q2, read-only: a read converts JOINT_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q3</ipxact:name>
          <ipxact:description>JOINT_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8A0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q3, read-only: a read converts JOINT_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q4</ipxact:name>
          <ipxact:description>JOINT_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8A8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q4, read-only: a read converts JOINT_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q5</ipxact:name>
          <ipxact:description>JOINT_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8B0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q5, read-only: a read converts JOINT_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_JOINT_Q6</ipxact:name>
          <ipxact:description>JOINT_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8B8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of JOINT_Q6, read-only: a read converts JOINT_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q1</ipxact:name>
          <ipxact:description>SOL_B0_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8C0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q1, read-only: a read converts SOL_B0_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q2</ipxact:name>
          <ipxact:description>SOL_B0_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8C8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q2, read-only: a read converts SOL_B0_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q3</ipxact:name>
          <ipxact:description>SOL_B0_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8D0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q3, read-only: a read converts SOL_B0_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q4</ipxact:name>
          <ipxact:description>SOL_B0_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8D8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q4, read-only: a read converts SOL_B0_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q5</ipxact:name>
          <ipxact:description>SOL_B0_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8E0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q5, read-only: a read converts SOL_B0_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B0_Q6</ipxact:name>
          <ipxact:description>SOL_B0_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8E8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B0_Q6, read-only: a read converts SOL_B0_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q1</ipxact:name>
          <ipxact:description>SOL_B1_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8F0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q1, read-only: a read converts SOL_B1_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q2</ipxact:name>
          <ipxact:description>SOL_B1_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h8F8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q2, read-only: a read converts SOL_B1_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q3</ipxact:name>
          <ipxact:description>SOL_B1_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h900</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q3, read-only: a read converts SOL_B1_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q4</ipxact:name>
          <ipxact:description>SOL_B1_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h908</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q4, read-only: a read converts SOL_B1_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q5</ipxact:name>
          <ipxact:description>SOL_B1_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h910</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q5, read-only: a read converts SOL_B1_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B1_Q6</ipxact:name>
          <ipxact:description>SOL_B1_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h918</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B1_Q6, read-only: a read converts SOL_B1_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q1</ipxact:name>
          <ipxact:description>SOL_B2_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h920</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q1, read-only: a read converts SOL_B2_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q2</ipxact:name>
          <ipxact:description>SOL_B2_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h928</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q2, read-only: a read converts SOL_B2_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q3</ipxact:name>
          <ipxact:description>SOL_B2_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h930</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q3, read-only: a read converts SOL_B2_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q4</ipxact:name>
          <ipxact:description>SOL_B2_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h938</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q4, read-only: a read converts SOL_B2_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q5</ipxact:name>
          <ipxact:description>SOL_B2_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h940</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q5, read-only: a read converts SOL_B2_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B2_Q6</ipxact:name>
          <ipxact:description>SOL_B2_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h948</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B2_Q6, read-only: a read converts SOL_B2_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q1</ipxact:name>
          <ipxact:description>SOL_B3_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h950</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q1, read-only: a read converts SOL_B3_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q2</ipxact:name>
          <ipxact:description>SOL_B3_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h958</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q2, read-only: a read converts SOL_B3_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q3</ipxact:name>
          <ipxact:description>SOL_B3_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h960</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q3, read-only: a read converts SOL_B3_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q4</ipxact:name>
          <ipxact:description>SOL_B3_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h968</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q4, read-only: a read converts SOL_B3_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q5</ipxact:name>
          <ipxact:description>SOL_B3_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h970</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q5, read-only: a read converts SOL_B3_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B3_Q6</ipxact:name>
          <ipxact:description>SOL_B3_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h978</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B3_Q6, read-only: a read converts SOL_B3_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q1</ipxact:name>
          <ipxact:description>SOL_B4_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h980</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q1, read-only: a read converts SOL_B4_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q2</ipxact:name>
          <ipxact:description>SOL_B4_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h988</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q2, read-only: a read converts SOL_B4_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q3</ipxact:name>
          <ipxact:description>SOL_B4_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h990</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q3, read-only: a read converts SOL_B4_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q4</ipxact:name>
          <ipxact:description>SOL_B4_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h998</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q4, read-only: a read converts SOL_B4_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q5</ipxact:name>
          <ipxact:description>SOL_B4_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9A0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q5, read-only: a read converts SOL_B4_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B4_Q6</ipxact:name>
          <ipxact:description>SOL_B4_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9A8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B4_Q6, read-only: a read converts SOL_B4_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q1</ipxact:name>
          <ipxact:description>SOL_B5_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9B0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q1, read-only: a read converts SOL_B5_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q2</ipxact:name>
          <ipxact:description>SOL_B5_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9B8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q2, read-only: a read converts SOL_B5_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q3</ipxact:name>
          <ipxact:description>SOL_B5_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9C0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q3, read-only: a read converts SOL_B5_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q4</ipxact:name>
          <ipxact:description>SOL_B5_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9C8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q4, read-only: a read converts SOL_B5_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q5</ipxact:name>
          <ipxact:description>SOL_B5_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9D0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q5, read-only: a read converts SOL_B5_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B5_Q6</ipxact:name>
          <ipxact:description>SOL_B5_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9D8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B5_Q6, read-only: a read converts SOL_B5_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q1</ipxact:name>
          <ipxact:description>SOL_B6_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9E0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q1, read-only: a read converts SOL_B6_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q2</ipxact:name>
          <ipxact:description>SOL_B6_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9E8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q2, read-only: a read converts SOL_B6_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q3</ipxact:name>
          <ipxact:description>SOL_B6_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9F0</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q3, read-only: a read converts SOL_B6_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q4</ipxact:name>
          <ipxact:description>SOL_B6_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'h9F8</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q4, read-only: a read converts SOL_B6_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q5</ipxact:name>
          <ipxact:description>SOL_B6_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA00</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q5, read-only: a read converts SOL_B6_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B6_Q6</ipxact:name>
          <ipxact:description>SOL_B6_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA08</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B6_Q6, read-only: a read converts SOL_B6_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q1</ipxact:name>
          <ipxact:description>SOL_B7_Q1 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA10</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q1, read-only: a read converts SOL_B7_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q2</ipxact:name>
          <ipxact:description>SOL_B7_Q2 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA18</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q2, read-only: a read converts SOL_B7_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q3</ipxact:name>
          <ipxact:description>SOL_B7_Q3 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA20</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q3, read-only: a read converts SOL_B7_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q4</ipxact:name>
          <ipxact:description>SOL_B7_Q4 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA28</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q4, read-only: a read converts SOL_B7_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q5</ipxact:name>
          <ipxact:description>SOL_B7_Q5 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA30</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q5, read-only: a read converts SOL_B7_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F64_SOL_B7_Q6</ipxact:name>
          <ipxact:description>SOL_B7_Q6 as binary64, converted in hardware [ro, binary64]</ipxact:description>
          <ipxact:addressOffset>'hA38</ipxact:addressOffset>
          <ipxact:size>64</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary64 pattern of SOL_B7_Q6, read-only: a read converts SOL_B7_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>64</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_PX</ipxact:name>
          <ipxact:description>POSE_PX as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA80</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_PX. A write converts the pattern into POSE_PX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PX keeps its value and a Start ends with ERR, ERR_CODE 0x020 (INPUT_ERR_BASE + 0), until POSE_PX is written again (directly or through a window). A read converts POSE_PX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_PY</ipxact:name>
          <ipxact:description>POSE_PY as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA84</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_PY. A write converts the pattern into POSE_PY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PY keeps its value and a Start ends with ERR, ERR_CODE 0x021 (INPUT_ERR_BASE + 1), until POSE_PY is written again (directly or through a window). A read converts POSE_PY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_PZ</ipxact:name>
          <ipxact:description>POSE_PZ as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA88</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_PZ. A write converts the pattern into POSE_PZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_PZ keeps its value and a Start ends with ERR, ERR_CODE 0x022 (INPUT_ERR_BASE + 2), until POSE_PZ is written again (directly or through a window). A read converts POSE_PZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_NX</ipxact:name>
          <ipxact:description>POSE_NX as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA8C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_NX. A write converts the pattern into POSE_NX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NX keeps its value and a Start ends with ERR, ERR_CODE 0x023 (INPUT_ERR_BASE + 3), until POSE_NX is written again (directly or through a window). A read converts POSE_NX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_NY</ipxact:name>
          <ipxact:description>POSE_NY as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA90</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_NY. A write converts the pattern into POSE_NY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NY keeps its value and a Start ends with ERR, ERR_CODE 0x024 (INPUT_ERR_BASE + 4), until POSE_NY is written again (directly or through a window). A read converts POSE_NY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_NZ</ipxact:name>
          <ipxact:description>POSE_NZ as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA94</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_NZ. A write converts the pattern into POSE_NZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_NZ keeps its value and a Start ends with ERR, ERR_CODE 0x025 (INPUT_ERR_BASE + 5), until POSE_NZ is written again (directly or through a window). A read converts POSE_NZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_OX</ipxact:name>
          <ipxact:description>POSE_OX as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA98</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_OX. A write converts the pattern into POSE_OX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OX keeps its value and a Start ends with ERR, ERR_CODE 0x026 (INPUT_ERR_BASE + 6), until POSE_OX is written again (directly or through a window). A read converts POSE_OX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_OY</ipxact:name>
          <ipxact:description>POSE_OY as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hA9C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_OY. A write converts the pattern into POSE_OY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OY keeps its value and a Start ends with ERR, ERR_CODE 0x027 (INPUT_ERR_BASE + 7), until POSE_OY is written again (directly or through a window). A read converts POSE_OY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_OZ</ipxact:name>
          <ipxact:description>POSE_OZ as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAA0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_OZ. A write converts the pattern into POSE_OZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_OZ keeps its value and a Start ends with ERR, ERR_CODE 0x028 (INPUT_ERR_BASE + 8), until POSE_OZ is written again (directly or through a window). A read converts POSE_OZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_AX</ipxact:name>
          <ipxact:description>POSE_AX as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAA4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_AX. A write converts the pattern into POSE_AX. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AX keeps its value and a Start ends with ERR, ERR_CODE 0x029 (INPUT_ERR_BASE + 9), until POSE_AX is written again (directly or through a window). A read converts POSE_AX as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_AY</ipxact:name>
          <ipxact:description>POSE_AY as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAA8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_AY. A write converts the pattern into POSE_AY. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AY keeps its value and a Start ends with ERR, ERR_CODE 0x02A (INPUT_ERR_BASE + 10), until POSE_AY is written again (directly or through a window). A read converts POSE_AY as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_POSE_AZ</ipxact:name>
          <ipxact:description>POSE_AZ as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAAC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of POSE_AZ. A write converts the pattern into POSE_AZ. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: POSE_AZ keeps its value and a Start ends with ERR, ERR_CODE 0x02B (INPUT_ERR_BASE + 11), until POSE_AZ is written again (directly or through a window). A read converts POSE_AZ as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q1</ipxact:name>
          <ipxact:description>CURRENT_Q1 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAB0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q1. A write converts the pattern into CURRENT_Q1. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q1 keeps its value and a Start ends with ERR, ERR_CODE 0x02C (INPUT_ERR_BASE + 12), until CURRENT_Q1 is written again (directly or through a window). A read converts CURRENT_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q2</ipxact:name>
          <ipxact:description>CURRENT_Q2 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAB4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q2. A write converts the pattern into CURRENT_Q2. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q2 keeps its value and a Start ends with ERR, ERR_CODE 0x02D (INPUT_ERR_BASE + 13), until CURRENT_Q2 is written again (directly or through a window). A read converts CURRENT_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q3</ipxact:name>
          <ipxact:description>CURRENT_Q3 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAB8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q3. A write converts the pattern into CURRENT_Q3. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q3 keeps its value and a Start ends with ERR, ERR_CODE 0x02E (INPUT_ERR_BASE + 14), until CURRENT_Q3 is written again (directly or through a window). A read converts CURRENT_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q4</ipxact:name>
          <ipxact:description>CURRENT_Q4 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hABC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q4. A write converts the pattern into CURRENT_Q4. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q4 keeps its value and a Start ends with ERR, ERR_CODE 0x02F (INPUT_ERR_BASE + 15), until CURRENT_Q4 is written again (directly or through a window). A read converts CURRENT_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q5</ipxact:name>
          <ipxact:description>CURRENT_Q5 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAC0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q5. A write converts the pattern into CURRENT_Q5. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q5 keeps its value and a Start ends with ERR, ERR_CODE 0x030 (INPUT_ERR_BASE + 16), until CURRENT_Q5 is written again (directly or through a window). A read converts CURRENT_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_CURRENT_Q6</ipxact:name>
          <ipxact:description>CURRENT_Q6 as binary32, converted in hardware [rw, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAC4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of CURRENT_Q6. A write converts the pattern into CURRENT_Q6. A value Q3.12 cannot hold (NaN, infinity, out of range) is refused: CURRENT_Q6 keeps its value and a Start ends with ERR, ERR_CODE 0x031 (INPUT_ERR_BASE + 17), until CURRENT_Q6 is written again (directly or through a window). A read converts CURRENT_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>false</ipxact:volatile>
            <ipxact:access>read-write</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q1</ipxact:name>
          <ipxact:description>JOINT_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAC8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q1, read-only: a read converts JOINT_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q2</ipxact:name>
          <ipxact:description>JOINT_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hACC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q2, read-only: a read converts JOINT_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q3</ipxact:name>
          <ipxact:description>JOINT_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAD0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q3, read-only: a read converts JOINT_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q4</ipxact:name>
          <ipxact:description>JOINT_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAD4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q4, read-only: a read converts JOINT_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q5</ipxact:name>
          <ipxact:description>JOINT_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAD8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q5, read-only: a read converts JOINT_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_JOINT_Q6</ipxact:name>
          <ipxact:description>JOINT_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hADC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of JOINT_Q6, read-only: a read converts JOINT_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:resets>
              <ipxact:reset>
                <ipxact:value>'h0</ipxact:value>
              </ipxact:reset>
            </ipxact:resets>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q1</ipxact:name>
          <ipxact:description>SOL_B0_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAE0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q1, read-only: a read converts SOL_B0_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q2</ipxact:name>
          <ipxact:description>SOL_B0_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAE4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q2, read-only: a read converts SOL_B0_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q3</ipxact:name>
          <ipxact:description>SOL_B0_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAE8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q3, read-only: a read converts SOL_B0_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q4</ipxact:name>
          <ipxact:description>SOL_B0_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAEC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q4, read-only: a read converts SOL_B0_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q5</ipxact:name>
          <ipxact:description>SOL_B0_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAF0</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q5, read-only: a read converts SOL_B0_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B0_Q6</ipxact:name>
          <ipxact:description>SOL_B0_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAF4</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B0_Q6, read-only: a read converts SOL_B0_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q1</ipxact:name>
          <ipxact:description>SOL_B1_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAF8</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q1, read-only: a read converts SOL_B1_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q2</ipxact:name>
          <ipxact:description>SOL_B1_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hAFC</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q2, read-only: a read converts SOL_B1_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q3</ipxact:name>
          <ipxact:description>SOL_B1_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB00</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q3, read-only: a read converts SOL_B1_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q4</ipxact:name>
          <ipxact:description>SOL_B1_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB04</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q4, read-only: a read converts SOL_B1_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q5</ipxact:name>
          <ipxact:description>SOL_B1_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB08</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q5, read-only: a read converts SOL_B1_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B1_Q6</ipxact:name>
          <ipxact:description>SOL_B1_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB0C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B1_Q6, read-only: a read converts SOL_B1_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q1</ipxact:name>
          <ipxact:description>SOL_B2_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB10</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q1, read-only: a read converts SOL_B2_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q2</ipxact:name>
          <ipxact:description>SOL_B2_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB14</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q2, read-only: a read converts SOL_B2_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q3</ipxact:name>
          <ipxact:description>SOL_B2_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB18</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q3, read-only: a read converts SOL_B2_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q4</ipxact:name>
          <ipxact:description>SOL_B2_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB1C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q4, read-only: a read converts SOL_B2_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q5</ipxact:name>
          <ipxact:description>SOL_B2_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB20</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q5, read-only: a read converts SOL_B2_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B2_Q6</ipxact:name>
          <ipxact:description>SOL_B2_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB24</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B2_Q6, read-only: a read converts SOL_B2_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q1</ipxact:name>
          <ipxact:description>SOL_B3_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB28</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q1, read-only: a read converts SOL_B3_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q2</ipxact:name>
          <ipxact:description>SOL_B3_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB2C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q2, read-only: a read converts SOL_B3_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q3</ipxact:name>
          <ipxact:description>SOL_B3_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB30</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q3, read-only: a read converts SOL_B3_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q4</ipxact:name>
          <ipxact:description>SOL_B3_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB34</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q4, read-only: a read converts SOL_B3_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q5</ipxact:name>
          <ipxact:description>SOL_B3_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB38</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q5, read-only: a read converts SOL_B3_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B3_Q6</ipxact:name>
          <ipxact:description>SOL_B3_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB3C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B3_Q6, read-only: a read converts SOL_B3_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q1</ipxact:name>
          <ipxact:description>SOL_B4_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB40</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q1, read-only: a read converts SOL_B4_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q2</ipxact:name>
          <ipxact:description>SOL_B4_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB44</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q2, read-only: a read converts SOL_B4_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q3</ipxact:name>
          <ipxact:description>SOL_B4_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB48</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q3, read-only: a read converts SOL_B4_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q4</ipxact:name>
          <ipxact:description>SOL_B4_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB4C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q4, read-only: a read converts SOL_B4_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q5</ipxact:name>
          <ipxact:description>SOL_B4_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB50</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q5, read-only: a read converts SOL_B4_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B4_Q6</ipxact:name>
          <ipxact:description>SOL_B4_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB54</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B4_Q6, read-only: a read converts SOL_B4_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q1</ipxact:name>
          <ipxact:description>SOL_B5_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB58</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q1, read-only: a read converts SOL_B5_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q2</ipxact:name>
          <ipxact:description>SOL_B5_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB5C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q2, read-only: a read converts SOL_B5_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q3</ipxact:name>
          <ipxact:description>SOL_B5_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB60</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q3, read-only: a read converts SOL_B5_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q4</ipxact:name>
          <ipxact:description>SOL_B5_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB64</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q4, read-only: a read converts SOL_B5_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q5</ipxact:name>
          <ipxact:description>SOL_B5_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB68</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q5, read-only: a read converts SOL_B5_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B5_Q6</ipxact:name>
          <ipxact:description>SOL_B5_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB6C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B5_Q6, read-only: a read converts SOL_B5_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q1</ipxact:name>
          <ipxact:description>SOL_B6_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB70</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q1, read-only: a read converts SOL_B6_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q2</ipxact:name>
          <ipxact:description>SOL_B6_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB74</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q2, read-only: a read converts SOL_B6_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q3</ipxact:name>
          <ipxact:description>SOL_B6_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB78</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q3, read-only: a read converts SOL_B6_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q4</ipxact:name>
          <ipxact:description>SOL_B6_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB7C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q4, read-only: a read converts SOL_B6_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q5</ipxact:name>
          <ipxact:description>SOL_B6_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB80</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q5, read-only: a read converts SOL_B6_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B6_Q6</ipxact:name>
          <ipxact:description>SOL_B6_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB84</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B6_Q6, read-only: a read converts SOL_B6_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q1</ipxact:name>
          <ipxact:description>SOL_B7_Q1 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB88</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q1, read-only: a read converts SOL_B7_Q1 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q2</ipxact:name>
          <ipxact:description>SOL_B7_Q2 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB8C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q2, read-only: a read converts SOL_B7_Q2 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q3</ipxact:name>
          <ipxact:description>SOL_B7_Q3 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB90</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q3, read-only: a read converts SOL_B7_Q3 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q4</ipxact:name>
          <ipxact:description>SOL_B7_Q4 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB94</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q4, read-only: a read converts SOL_B7_Q4 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q5</ipxact:name>
          <ipxact:description>SOL_B7_Q5 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB98</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q5, read-only: a read converts SOL_B7_Q5 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
        <ipxact:register>
          <ipxact:name>F32_SOL_B7_Q6</ipxact:name>
          <ipxact:description>SOL_B7_Q6 as binary32, converted in hardware [ro, binary32]</ipxact:description>
          <ipxact:addressOffset>'hB9C</ipxact:addressOffset>
          <ipxact:size>32</ipxact:size>
          <ipxact:field>
            <ipxact:name>VALUE</ipxact:name>
            <ipxact:description>IEEE-754 binary32 pattern of SOL_B7_Q6, read-only: a read converts SOL_B7_Q6 as it is (exact)</ipxact:description>
            <ipxact:bitOffset>0</ipxact:bitOffset>
            <ipxact:bitWidth>32</ipxact:bitWidth>
            <ipxact:volatile>true</ipxact:volatile>
            <ipxact:access>read-only</ipxact:access>
          </ipxact:field>
        </ipxact:register>
      </ipxact:addressBlock>
      <ipxact:addressUnitBits>8</ipxact:addressUnitBits>
    </ipxact:memoryMap>
  </ipxact:memoryMaps>
  <ipxact:model>
    <ipxact:views>
      <ipxact:view>
        <ipxact:name>verilog</ipxact:name>
        <ipxact:envIdentifier>:*Simulation:</ipxact:envIdentifier>
        <ipxact:envIdentifier>:*Synthesis:</ipxact:envIdentifier>
        <ipxact:componentInstantiationRef>verilog_implementation</ipxact:componentInstantiationRef>
      </ipxact:view>
      <ipxact:view>
        <ipxact:name>vhdl</ipxact:name>
        <ipxact:envIdentifier>:*Simulation:</ipxact:envIdentifier>
        <ipxact:envIdentifier>:*Synthesis:</ipxact:envIdentifier>
        <ipxact:componentInstantiationRef>vhdl_implementation</ipxact:componentInstantiationRef>
      </ipxact:view>
    </ipxact:views>
    <ipxact:instantiations>
      <ipxact:componentInstantiation>
        <ipxact:name>verilog_implementation</ipxact:name>
        <ipxact:language>Verilog</ipxact:language>
        <ipxact:moduleName>ikcordic_axil</ipxact:moduleName>
        <ipxact:fileSetRef>
          <ipxact:localName>verilog_files</ipxact:localName>
        </ipxact:fileSetRef>
      </ipxact:componentInstantiation>
      <ipxact:componentInstantiation>
        <ipxact:name>vhdl_implementation</ipxact:name>
        <ipxact:language>VHDL</ipxact:language>
        <ipxact:moduleName>ikcordic_axil</ipxact:moduleName>
        <ipxact:architectureName>rtl</ipxact:architectureName>
        <ipxact:fileSetRef>
          <ipxact:localName>vhdl_files</ipxact:localName>
        </ipxact:fileSetRef>
      </ipxact:componentInstantiation>
    </ipxact:instantiations>
    <ipxact:ports>
      <ipxact:port>
        <ipxact:name>s_axil_awprot</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>2</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_awvalid</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_wdata</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>31</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_wstrb</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>3</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_wvalid</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_bready</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_araddr</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>11</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_arprot</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>2</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_arvalid</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_rready</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>clk</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>rst</ipxact:name>
        <ipxact:description>synchronous reset, active high</ipxact:description>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_awready</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_wready</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_bresp</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>1</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_bvalid</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_arready</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_rdata</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>31</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_rresp</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>1</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_rvalid</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>irq</ipxact:name>
        <ipxact:description>interrupt, high while IRQ_PENDING &amp; IRQ_ENABLE is not 0</ipxact:description>
        <ipxact:wire>
          <ipxact:direction>out</ipxact:direction>
        </ipxact:wire>
      </ipxact:port>
      <ipxact:port>
        <ipxact:name>s_axil_awaddr</ipxact:name>
        <ipxact:wire>
          <ipxact:direction>in</ipxact:direction>
          <ipxact:vectors>
            <ipxact:vector>
              <ipxact:left>11</ipxact:left>
              <ipxact:right>0</ipxact:right>
            </ipxact:vector>
          </ipxact:vectors>
        </ipxact:wire>
      </ipxact:port>
    </ipxact:ports>
  </ipxact:model>
  <ipxact:fileSets>
    <ipxact:fileSet>
      <ipxact:name>verilog_files</ipxact:name>
      <ipxact:file>
        <ipxact:name>../verilog/ikcordic_axil.v</ipxact:name>
        <ipxact:fileType>verilogSource</ipxact:fileType>
        <ipxact:logicalName>work</ipxact:logicalName>
      </ipxact:file>
    </ipxact:fileSet>
    <ipxact:fileSet>
      <ipxact:name>vhdl_files</ipxact:name>
      <ipxact:file>
        <ipxact:name>../vhdl/ikcordic_axil.vhd</ipxact:name>
        <ipxact:fileType>vhdlSource-93</ipxact:fileType>
        <ipxact:logicalName>work</ipxact:logicalName>
      </ipxact:file>
    </ipxact:fileSet>
  </ipxact:fileSets>
  <ipxact:description>ikcordic_axil: the ikcordic CORDIC inverse-kinematics co-processor behind AXI4-Lite, Q3.12, robot paper. Generated by ikcordic 0.1.0 (make generate); do not edit.</ipxact:description>
  <ipxact:parameters>
    <ipxact:parameter parameterId="width" resolve="immediate" type="int">
      <ipxact:name>WIDTH</ipxact:name>
      <ipxact:description>fixed-point width (bits); fixed when the HDL was generated</ipxact:description>
      <ipxact:value>16</ipxact:value>
    </ipxact:parameter>
    <ipxact:parameter parameterId="frac" resolve="immediate" type="int">
      <ipxact:name>FRAC</ipxact:name>
      <ipxact:description>fraction bits; fixed when the HDL was generated</ipxact:description>
      <ipxact:value>12</ipxact:value>
    </ipxact:parameter>
    <ipxact:parameter parameterId="iterations" resolve="immediate" type="int">
      <ipxact:name>ITERATIONS</ipxact:name>
      <ipxact:description>CORDIC iterations; fixed when the HDL was generated</ipxact:description>
      <ipxact:value>18</ipxact:value>
    </ipxact:parameter>
    <ipxact:parameter parameterId="guard_bits" resolve="immediate" type="int">
      <ipxact:name>GUARD_BITS</ipxact:name>
      <ipxact:description>CORDIC guard bits; fixed when the HDL was generated</ipxact:description>
      <ipxact:value>5</ipxact:value>
    </ipxact:parameter>
    <ipxact:parameter parameterId="addr_bits" resolve="immediate" type="int">
      <ipxact:name>ADDR_BITS</ipxact:name>
      <ipxact:description>register word address bits; fixed when the HDL was generated</ipxact:description>
      <ipxact:value>10</ipxact:value>
    </ipxact:parameter>
    <ipxact:parameter parameterId="robot" resolve="immediate" type="string">
      <ipxact:name>ROBOT</ipxact:name>
      <ipxact:description>robot whose constants are built in; fixed when the HDL was generated</ipxact:description>
      <ipxact:value>"paper"</ipxact:value>
    </ipxact:parameter>
  </ipxact:parameters>
</ipxact:component>
