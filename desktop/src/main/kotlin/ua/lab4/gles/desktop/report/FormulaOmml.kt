package ua.lab4.gles.desktop.report

import org.joml.Vector3fc
import ua.lab4.gles.engine.lighting.FormulaDefinition
import ua.lab4.gles.engine.lighting.FormulaTerm
import ua.lab4.gles.engine.lighting.FormulaText
import ua.lab4.gles.engine.lighting.FormulaWriter
import ua.lab4.gles.engine.lighting.LightingControls
import ua.lab4.gles.engine.lighting.LightingFormula
import ua.lab4.gles.engine.lighting.ModelOption
import ua.lab4.gles.engine.lighting.TermKind
import ua.lab4.gles.engine.scene.LightingLab
import ua.lab4.gles.engine.scene.Mode

/**
 * The engine's [LightingFormula] as a Word equation (OMML), the report's rendering of the one model the app's hint
 * renders as text (FormulaText): C_res = F(D)·(K_a C_a C_p + K_d cos θ C C_p + K_s cos^p α C) (the ambient term
 * outside F(D) when the formula says so; with several lights K_a C_a C_p + Σ_j F(D_j)·(…), each light's symbols
 * indexed j), then F(D), C, C_a, C_p as the formula defines them, j's range and each option's part (written once, in
 * its declaration: [ModelOption.note]), with the numbers in [ReportLanguage]'s notation (0,30 in Ukrainian).
 */
object FormulaOmml {
    /** The defaults of every mode, in the assignment's order (what each mode draws when it opens). */
    fun defaults(): Map<Mode, LightingControls> = LightingLab().scenes.mapValues { it.value.defaultControls }

    /** [formula] as the OMML content of one equation. */
    fun of(formula: LightingFormula, language: ReportLanguage): String {
        val result = Omml.sub(Omml.italic("C"), Omml.italic("res")) + Omml.upright("=")
        val parts = listOf(result + sum(formula, language)) +
            formula.definitions.map { definition(it, language, formula.lights) } + options(formula)
        return parts.joinToString(Equation.comma)
    }

    /** The right-hand side, as FormulaText writes it. */
    private fun sum(formula: LightingFormula, l: ReportLanguage): String {
        val several = formula.lights > 1
        fun joined(terms: List<FormulaTerm>) = terms.joinToString(PLUS) { term(it, l, several) }
        if (formula.terms.isEmpty()) return Omml.upright("0")
        val grouped = formula.grouped
        if (grouped.isEmpty()) return joined(formula.ungrouped)
        val sigma = if (several) Omml.sub(Omml.upright("∑"), Omml.italic("j")) else ""
        val dim = if (formula.dimmed) Omml.italic("F") + Omml.delimited(indexed("D", several)) + DOT else ""
        val before = formula.ungrouped.let { if (it.isEmpty()) "" else joined(it) + PLUS }
        return before + sigma + dim + Omml.delimited(joined(grouped))
    }

    /** j's range, then each option's part ([ModelOption.note]: Blinn-Phong's cos α, the per-vertex blend). */
    private fun options(formula: LightingFormula): List<String> = buildList {
        if (formula.lights > 1) add(Omml.italic("j") + Omml.upright("=1…${formula.lights}"))
        ModelOption.ALL.mapNotNullTo(this) { it.note(formula.options)?.invoke(Equation) }
    }

    /** The options' parts as OMML. */
    private object Equation : FormulaWriter {
        override fun upright(text: String) = Omml.upright(text)
        override fun italic(text: String) = Omml.italic(text)
        override fun sub(base: String, index: String) = Omml.sub(base, index)
        override fun fraction(numerator: String, denominator: String) = Omml.fraction(numerator, denominator)
        override fun delimited(inner: String, open: String, close: String) = Omml.delimited(inner, open, close)
        override val equals = Omml.upright("=")
        override val plus = PLUS
        override val dot = DOT
        override val times = ""
        override val comma = Omml.upright(",") + Omml.QUAD
    }

    /** [letter] indexed j when [several] lights are summed. */
    private fun indexed(letter: String, several: Boolean) =
        if (several) Omml.sub(Omml.italic(letter), Omml.italic("j")) else Omml.italic(letter)

    private fun term(t: FormulaTerm, l: ReportLanguage, several: Boolean): String {
        val k = t.coefficient?.let { number(it, l) }
        val light = indexed("C", several)
        val surface = Omml.sub(Omml.italic("C"), Omml.italic("p"))
        return when (t.kind) {
            TermKind.AMBIENT -> (k ?: symbol("K", "a")) + Omml.sub(Omml.italic("C"), Omml.italic("a")) + surface

            TermKind.DIFFUSE -> (k ?: symbol("K", "d")) + Omml.upright("cos") + indexed("θ", several) + light + surface

            TermKind.SPECULAR -> {
                val p = t.exponent?.let { power(it, l) } ?: Omml.italic("p")
                (k ?: symbol("K", "s")) + Omml.sup(Omml.upright("cos"), p) + indexed("α", several) + light
            }
        }
    }

    private fun definition(d: FormulaDefinition, l: ReportLanguage, lights: Int): String = when (d) {
        is FormulaDefinition.Attenuation -> {
            val kq = d.kq?.let { number(it, l) } ?: symbol("k", "q")
            F_OF_D + Omml.upright("=") +
                Omml.fraction(
                    Omml.upright("1"),
                    Omml.upright("1+") + kq + Omml.sup(Omml.italic("D"), Omml.upright("2"))
                )
        }

        is FormulaDefinition.Light ->
            (if (lights > 1) symbol("C", "1") else Omml.italic("C")) + Omml.upright("=") +
                Omml.upright(l.number(d.intensity.toDouble(), 1)) +
                Omml.upright("⋅") + rgb(d.color, l)

        FormulaDefinition.AmbientIsLight -> Omml.sub(Omml.italic("C"), Omml.italic("a")) + Omml.upright("=") +
            (if (lights > 1) symbol("C", "1") else Omml.italic("C"))

        is FormulaDefinition.Surface -> Omml.sub(Omml.italic("C"), Omml.italic("p")) + Omml.upright("=") +
            rgb(d.color, l)
    }

    private fun symbol(letter: String, index: String) = Omml.sub(Omml.italic(letter), Omml.italic(index))

    private fun number(x: Float, l: ReportLanguage) = Omml.upright(l.number(x.toDouble()))

    /** p: whole as it is (200) by the hint's rule ([FormulaText.isWhole]), else with one decimal. */
    private fun power(p: Float, l: ReportLanguage): String =
        Omml.upright(if (FormulaText.isWhole(p)) "${Math.round(p)}" else l.number(p.toDouble(), 1))

    private fun rgb(v: Vector3fc, l: ReportLanguage): String {
        val separator = if (l.decimalComma) "; " else ", "
        return Omml.delimited(
            Omml.upright(listOf(v.x(), v.y(), v.z()).joinToString(separator) { channel(it, l) })
        )
    }

    private fun channel(x: Float, l: ReportLanguage): String {
        val whole = Math.round(x)
        return if (x == whole.toFloat()) "$whole" else l.number(x.toDouble())
    }

    private val F_OF_D = Omml.italic("F") + Omml.delimited(Omml.italic("D"))
    private val PLUS = Omml.upright("+")
    private val DOT = Omml.upright("⋅")
}
