"""Running the generated co-processor in an HDL simulator (cocotb): host-bus driver, IK
batch runner, simulator build wrapper."""
