stance: {torso_height_m: .nan}
