package ua.lab4.gles.app.workbench

import kotlin.math.log10
import kotlin.math.pow
import kotlin.math.roundToInt
import ua.lab4.gles.R
import ua.lab4.gles.engine.lighting.Coefficient

/**
 * How a workbench SeekBar (0..[STEPS]) maps to a value: linear from [min] to [max] in steps of [step], or, for p,
 * logarithmic (each third of the bar one decade: 1, 10, 100, 1000), rounded to a whole number from 10 up.
 * Values outside the range are clamped; non-finite ones go to [min]. [spokenName] is the string resource TalkBack
 * says for the bar ("intensity").
 */
enum class SliderScale(val coefficient: Coefficient, val step: Float, val logarithmic: Boolean, val spokenName: Int) {
    KA(Coefficient.KA, 0.01f, false, R.string.spoken_ka),
    KD(Coefficient.KD, 0.01f, false, R.string.spoken_kd),
    KS(Coefficient.KS, 0.01f, false, R.string.spoken_ks),
    SHININESS(Coefficient.SHININESS, 0.1f, true, R.string.spoken_shininess),
    KQ(Coefficient.KQ, 0.01f, false, R.string.spoken_kq),
    INTENSITY(Coefficient.INTENSITY, 0.05f, false, R.string.spoken_intensity)
    ;

    /** The coefficient's symbol and range (the engine's [Coefficient]). */
    val symbol: String get() = coefficient.symbol
    val min: Float get() = coefficient.min
    val max: Float get() = coefficient.max

    /** The bar position showing [value]. */
    fun toProgress(value: Float): Int {
        val v = if (value.isFinite()) value.coerceIn(min, max) else min
        val fraction = if (logarithmic) log10(v / min) / log10(max / min) else (v - min) / (max - min)
        return (fraction * STEPS).roundToInt().coerceIn(0, STEPS)
    }

    /** The value at bar position [progress], rounded to the scale's resolution. */
    fun toValue(progress: Int): Float {
        val fraction = progress.coerceIn(0, STEPS).toFloat() / STEPS
        if (!logarithmic) return (min + fraction * (max - min)).roundTo(step).coerceIn(min, max)
        val v = min * (max / min).pow(fraction)
        return (if (v >= WHOLE_FROM) v.roundToInt().toFloat() else v.roundTo(step)).coerceIn(min, max)
    }

    private fun Float.roundTo(s: Float) = (this / s).roundToInt() * s

    companion object {
        /** SeekBar max. */
        const val STEPS = 600
        private const val WHOLE_FROM = 10f
    }
}
