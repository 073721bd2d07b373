"""The co-processor of Fig. 8: register map (IO), CM microcode and sequencer, top wiring."""
