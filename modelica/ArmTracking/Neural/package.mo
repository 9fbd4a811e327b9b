within ArmTracking;
package Neural "Two-layer perceptron 2-3-2 of section 4.4 and Appendix D, trained by steepest-descent backpropagation (eqs 4.12-4.17) or by Levenberg-Marquardt (chapter 5's future work): thesis modes (PerceptronThesis, PerceptronLMThesis) and online modes (PerceptronOnline, PerceptronLMOnline)"
  annotation(Documentation(info="<html>
<p>Network (figure 4.8, Appendix D.1): a1 = logsig(W1*x + b1) (3 hidden neurons), y = W2*a1 + b2
(2 linear output neurons), weights W1[3,2], b1[3], W2[2,3], b2[2].</p>
<p>Training input: the teaching signal <code>e</code>. Appendix D sets S2 = -2*[PD output] (OTC: PD + FFC
output), i.e. it treats the controller output as the output error in the sense target - output
(Hagan's convention, e = t - a, S2 = -2 F2' (t - a)). Equation 4.5 prints e = a - a_d together with
S2 = -2 F2' e (4.16): read literally, that pair would be gradient ascent; the code's sign is the
descent one and is used here. With E = e'e and target = y + e, a step moves y towards y + e: the
network takes over what the PD controller still has to supply, which drives the index to zero.</p>
<p>Learning modes (scenario parameter <code>nn_learningMode</code> or the choice of block):</p>
<ul>
<li><b>1, thesis</b> (<code>PerceptronThesis</code>, continuous-time algorithm): at every evaluation
the weights are reset to Appendix D's initial values (W1 = 0.5, b1 = -0.3, W2 = 0.2, b2 = -1), then N
steepest-descent iterations are made on the present teaching signal (39 for OTC, 40 for FEL), and
the output is computed with the final weights. Appendix D reads the hidden net input n1 from an
equation in W1, b1 that its own algorithm assigns: an algebraic loop whose only consistent
reading is the usual backpropagation one, so here the hidden layer is recomputed from the
current weights at every iteration. The teaching signal does not change during the iterations (it
is the plant's present PD output, which depends on states only), so the output is a static
function y = f_N(x, e) of the present signals and nothing is carried over in time.</li>
<li><b>2, online</b> (<code>PerceptronOnline</code>, when-sampled algorithm): the weights are discrete
states, one step of the same rule every Ts seconds from t = 0, so what is learnt carries over.</li>
</ul>
<p>Levenberg-Marquardt (<code>PerceptronLM</code>, parameter <code>online</code>; scenario models
<code>ArmFELLM</code>, <code>ArmOTCLM</code>):</p>
<ul>
<li><b>thesis mode</b> (<code>PerceptronLMThesis</code>): as mode 1, but the N
iterations are Levenberg-Marquardt trials (<code>Functions.lmStep</code>) towards the target
t = y(initial weights) + e: Jacobian J (2 x 17) of the outputs with respect to all weights and
biases (<code>Functions.lmJacobian</code>), (J'J + mu I) dw = J'r with r = t - y(w) solved by a
Cholesky factorisation written with loops (<code>Functions.choleskySolve</code>); a trial that lowers
|r|^2 is kept and mu divided by beta, otherwise it is rejected and mu multiplied by beta. One
sample is fitted exactly in a few trials, so the output is y0(x) + e: a gain of 1 on the teaching
signal, where N steepest-descent steps that keep e fixed give c(x) N (c = 0.31 at x = 0, 0.80 at
x = 10 rad).</li>
<li><b>online mode</b> (<code>PerceptronLMOnline</code>): weights and mu are
discrete states, one trial on the present sample every Ts. mu has a floor (muMinOnline): one
sample's trial takes over the share lambda/(lambda + mu) of the teaching signal (lambda the
eigenvalue of JJ', 1.5 to 4 here), so the floor sets how aggressive the update is; mu = 1/(2 alpha)
gives about the steepest-descent step.</li>
</ul>
<p>The Levenberg-Marquardt networks are separate blocks (and separate scenario models on the
partial bases <code>PartialArmFEL</code>, <code>PartialArmOTC</code>) so that <code>ArmFEL</code> and
<code>ArmOTC</code> stay within what rumoca, the independent route of their reference results,
compiles: rumoca refuses the Levenberg-Marquardt functions.</p>
</html>"));
end Neural;
