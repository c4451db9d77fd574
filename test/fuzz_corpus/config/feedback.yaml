preview: {integral: true, com_feedback: 0.2}
balance: {com_feedback_gain: 0.3, com_velocity_feedback_gain: 0.1}
