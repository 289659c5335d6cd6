"""The four confidence classifiers, their training and their export (arrives with the classifiers issue)."""
