/**
 * The ball's physics in a closed field: flight with drag and Magnus, exact rolling, and bounces
 * off the ground, walls, nets, posts and crossbar resolved at their true contact times.
 * {@link qsoccer.physics.BallPhysics} is the entry point; {@link qsoccer.physics.Pitch} holds
 * the field's dimensions.
 */
package qsoccer.physics;
