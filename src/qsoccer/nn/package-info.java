/**
 * A small generic feed-forward network (one sigmoid hidden layer, sigmoid outputs) with
 * hand-written online back-propagation, a trainer with a stop rule, and the network text file.
 * It knows nothing about football: inputs are bits, outputs are indices.
 */
package qsoccer.nn;
