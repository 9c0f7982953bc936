package ua.lab4.gles.engine.lighting

import java.util.Locale
import org.joml.Vector3fc

/**
 * A [LightingFormula] as the hint's text (the same in every language: only symbols). First line:
 * Cres = F(D)·(Ka·Ca·Cp + Kd·cosθ·C·Cp + Ks·cosᵖα·C) with the formula's terms and their values (Cres = 0 without
 * a term; Ka·Ca·Cp + F(D)·(…) with the ambient term outside F(D)); second, when the formula has definitions or
 * options, those joined by "; ": F(D), C = I·colour, Ca, Cp, then j's range and each option's part of the formula
 * ([ModelOption.note]). Numbers use a decimal point.
 */
public object FormulaText {
    /** The formula [c] draws with [lights] lights ([LightingFormula.of]) as text. */
    public fun of(c: LightingControls, lights: Int = 1): String = of(LightingFormula.of(c, lights))

    /** [formula] as text: one line, or two when it has definitions. */
    public fun of(formula: LightingFormula): String {
        val symbols = formula.definitions.map { definition(it, formula.lights) } + options(formula)
        val first = "Cres = " + sum(formula)
        return if (symbols.isEmpty()) first else "$first\n" + symbols.joinToString("; ")
    }

    /**
     * The right-hand side: the terms, F(D) around them (or, ambient outside, around all but the ambient term); with
     * several lights Ka·Ca·Cp + Σ F(Dj)·(…), each light's symbols indexed j.
     */
    private fun sum(formula: LightingFormula): String {
        val j = if (formula.lights > 1) "j" else ""
        fun joined(terms: List<FormulaTerm>) = terms.joinToString(" + ") { term(it, j) }
        if (formula.terms.isEmpty()) return "0"
        val grouped = formula.grouped
        if (grouped.isEmpty()) return joined(formula.ungrouped)
        val sigma = if (formula.lights > 1) "Σ " else ""
        val dim = if (formula.dimmed) "F(D$j)·" else ""
        val before = formula.ungrouped.let { if (it.isEmpty()) "" else "${joined(it)} + " }
        return "$before$sigma$dim(${joined(grouped)})"
    }

    /** j's range, then each option's part ([ModelOption.note]: Blinn-Phong's cosα = N·H, the per-vertex blend). */
    private fun options(formula: LightingFormula): List<String> = ArrayList<String>().apply {
        if (formula.lights > 1) add("j = 1…${formula.lights}")
        ModelOption.ALL.mapNotNullTo(this) { it.note(formula.options)?.invoke(Plain) }
    }

    /** The options' parts as plain text: `cosα = N·H, H = (L + V)/|L + V|`. */
    private object Plain : FormulaWriter {
        override fun upright(text: String) = text
        override fun italic(text: String) = text
        override fun sub(base: String, index: String) =
            base + if (index.all { it in '0'..'9' }) index.map { SUBSCRIPTS[it - '0'] }.joinToString("") else index
        override fun fraction(numerator: String, denominator: String) = "($numerator)/$denominator"
        override fun delimited(inner: String, open: String, close: String) = "$open$inner$close"
        override val equals = " = "
        override val plus = " + "
        override val dot = "·"
        override val times = "·"
        override val comma = ", "
    }

    /** One term; [j] ("j" or "") indexes the light's symbols θ, α and C. */
    private fun term(t: FormulaTerm, j: String = ""): String = when (t.kind) {
        TermKind.AMBIENT -> "${n(t.coefficient, "Ka")}·Ca·Cp"
        TermKind.DIFFUSE -> "${n(t.coefficient, "Kd")}·cosθ$j·C$j·Cp"
        TermKind.SPECULAR -> "${n(t.coefficient, "Ks")}·cos${t.exponent?.let { exponent(it) } ?: "ᵖ"}α$j·C$j"
    }

    /** [d] as text; with several [lights] the light's C is light 1's, C1. */
    private fun definition(d: FormulaDefinition, lights: Int): String = when (d) {
        is FormulaDefinition.Attenuation -> "F(D) = 1/(1 + ${n(d.kq, "kq")}·D²)"
        is FormulaDefinition.Light -> "C${if (lights > 1) "1" else ""} = ${n1(d.intensity)}·${rgb(d.color)}"
        FormulaDefinition.AmbientIsLight -> "Ca = C${if (lights > 1) "1" else ""}"
        is FormulaDefinition.Surface -> "Cp = ${rgb(d.color)}"
    }

    /** p as a superscript when it [isWhole] (cos²⁰⁰α), else as ^(p). */
    public fun exponent(p: Float): String {
        if (!isWhole(p)) return "^(${"%.1f".format(Locale.ROOT, p)})"
        return Math.round(p).toString().map { SUPERSCRIPTS[it - '0'] }.joinToString("")
    }

    /** Whether p is written as a whole number (within 0.05 of one): the hint's and the report's one rule. */
    public fun isWhole(p: Float): Boolean = kotlin.math.abs(p - Math.round(p)) <= WHOLE_EPSILON

    private fun n(x: Float?, symbol: String) = x?.let { "%.2f".format(Locale.ROOT, it) } ?: symbol
    private fun n1(x: Float) = "%.1f".format(Locale.ROOT, x)
    private fun rgb(v: Vector3fc) = "(${g(v.x())}, ${g(v.y())}, ${g(v.z())})"
    private fun g(x: Float): String {
        val whole = Math.round(x)
        return if (x == whole.toFloat()) whole.toString() else "%.2f".format(Locale.ROOT, x)
    }

    private const val SUPERSCRIPTS = "⁰¹²³⁴⁵⁶⁷⁸⁹"
    private const val SUBSCRIPTS = "₀₁₂₃₄₅₆₇₈₉"
    private const val WHOLE_EPSILON = 0.05f
}
