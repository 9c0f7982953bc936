package ua.lab4.gles.desktop.report

import java.io.File
import java.util.zip.ZipFile
import org.joml.Vector3d
import org.joml.Vector3f
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.engine.lighting.Lighting
import ua.lab4.gles.engine.lighting.LightingModel
import ua.lab4.gles.engine.lighting.PhongTerms
import ua.lab4.gles.engine.lighting.ProbeText

/** The report's probe table: the app's readout numbers ([ProbeText]), with the language's decimal separator. */
class ProbeTableTest {
    @TempDir
    lateinit var dir: File

    /** The Pyramid's formula at a point of the board, a light up and to the side, the eye above. */
    private val terms = LightingModel.evaluate(
        Lighting.PYRAMID,
        Vector3d(0.3, 0.0, -0.2),
        Vector3d(0.0, 1.0, 0.0),
        Vector3d(1.0, 1.5, 0.5),
        Vector3d(0.0, 3.0, 2.0),
        Vector3f(0.9f, 0.5f, 0.2f),
        PhongTerms()
    )

    private fun text(language: ReportLanguage): String {
        val file = File(dir, "probe-${language.code}.docx")
        ReportDocument.fromReference().use { doc ->
            ProbeTable.write(doc, "probe", terms, ReportTexts.of(language))
            doc.save(file)
        }
        val xml = ZipFile(file).use { z -> z.getInputStream(z.getEntry("word/document.xml")).reader().readText() }
        return Regex("<w:t[^>]*>([^<]*)</w:t>").findAll(xml).joinToString(" ") { it.groupValues[1] }
    }

    @Test
    fun `the table has the readout's decimals, F(D) with three, and the language's separator`() {
        val uk = text(ReportLanguage.UK)
        val f = ProbeText.fields(terms, decimalComma = true)
        assertTrue(f.geometry.joinToString(" ") in uk, uk)
        assertTrue(f.attenuation.matches(Regex("\\d,\\d{3}")), f.attenuation)
        assertTrue("де N·L = cos θ = ${f.cosTheta}." in uk && "N = (0,00; 1,00; 0,00)" in uk, uk)
        val en = text(ReportLanguage.EN)
        assertTrue(ProbeText.fields(terms).geometry.joinToString(" ") in en, en)
        assertTrue("where N·L = cos θ = ${ProbeText.fields(terms).cosTheta}." in en, en)
    }
}
