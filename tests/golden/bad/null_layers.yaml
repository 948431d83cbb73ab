stylc: 1
layers:
