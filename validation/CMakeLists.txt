# validation cases are added here
