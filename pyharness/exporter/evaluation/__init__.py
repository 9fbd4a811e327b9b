"""The parts of :class:`..evaluator.Evaluator`, one module per concern."""
