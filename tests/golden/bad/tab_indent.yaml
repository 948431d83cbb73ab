stylc: 1
layers:
	- behavior: diffuse
