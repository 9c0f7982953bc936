package ua.lab4.gles.desktop.report

import org.joml.Vector3dc
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeText

/**
 * The probe's numbers under the workbench figure: the angles, their cosines, D and F(D) as a table, then the vectors
 * N, L, R, V (unit, world space) and the check R = 2(N·L)N − L, in the language's notation. Every number is the
 * engine's [ProbeText] (the decimals the app's readout shows), with the language's decimal separator.
 */
object ProbeTable {
    fun write(doc: ReportDocument, caption: String, t: PhongTerms, texts: ReportTexts) {
        val l = texts.language
        val f = ProbeText.fields(t, l.decimalComma)
        val head = listOf("θ, °", "α, °", "cos θ", "cosᵖ α", "D", "F(D)")
        doc.table(caption, head, listOf(f.geometry), head.map { 1 })
        fun n(x: Double) = ProbeText.number(x, ProbeText.LENGTH, l.decimalComma)
        fun v(x: Vector3dc) = "(${n(x.x())}; ${n(x.y())}; ${n(x.z())})"
        val where = if (l == ReportLanguage.UK) "де" else "where"
        val vectors = "N = ${v(t.normal)}, L = ${v(t.toLight)}, R = ${v(t.reflected)}, V = ${v(t.toEye)}; " +
            "R = 2(N·L)N − L, $where N·L = cos θ = ${f.cosTheta}."
        doc.plain("BodyText", vectors)
    }
}
