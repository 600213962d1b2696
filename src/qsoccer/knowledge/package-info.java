/**
 * What learners know, as pure data: the averaged Q table of (inputs, action) training data
 * (thesis Figure 4-3), the per-match log of decisions that rewards are propagated back along,
 * knowledge transfer between learners of a role, the training-set filter (thesis 4.2) and the
 * {@code experience-<number>.csv} file. No football rules live here: inputs are 35 bits and
 * actions are the numbers 1-28.
 */
package qsoccer.knowledge;
