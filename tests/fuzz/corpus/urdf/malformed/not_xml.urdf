hello, I am not a robot
