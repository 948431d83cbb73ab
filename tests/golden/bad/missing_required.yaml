name: no version and no layers
description: both required keys are missing
