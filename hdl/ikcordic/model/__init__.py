"""Golden models: forward kinematics, closed-form float IK, the paper's circle experiment."""
