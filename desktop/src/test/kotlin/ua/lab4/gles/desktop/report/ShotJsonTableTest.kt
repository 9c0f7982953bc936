package ua.lab4.gles.desktop.report

import java.awt.image.BufferedImage
import java.io.File
import java.nio.file.Path
import java.util.Locale
import javax.imageio.ImageIO
import org.junit.jupiter.api.Assertions.assertEquals
import org.junit.jupiter.api.Assertions.assertFalse
import org.junit.jupiter.api.Assertions.assertTrue
import org.junit.jupiter.api.Test
import org.junit.jupiter.api.io.TempDir
import ua.lab4.gles.desktop.report.ScreenSet.ScreenKind
import ua.lab4.gles.engine.scene.Mode

/**
 * The app's report shot (a PNG with the JSON beside it, PhoneScreen.save's shape) under the Diffuse figure, from the
 * fixtures in src/test/resources/report-shots/<case>/diffuse-1.json: a JSON that holds gives the table exactly its
 * state (the moved light, or both of two, its coefficients, F(D) under the light or under each of two); one that does
 * not parse, holds garbage or names another mode gives ONE line and the table of what the picture cannot contradict.
 */
class ShotJsonTableTest {
    @TempDir
    lateinit var dir: Path

    private val texts = ReportTexts.of(ReportLanguage.UK)

    /**
     * The Diffuse figure's facts for the fixture [case] (its JSON beside a picture), and its parameter table in
     * [language].
     */
    private fun diffuse(
        case: String,
        language: ReportLanguage = ReportLanguage.UK
    ): Pair<FigureFacts, ParameterTable> {
        val shots = File(dir.toFile(), "$case-$language").apply { mkdirs() }
        File("src/test/resources/report-shots/$case/diffuse-1.json").copyTo(File(shots, "diffuse-1.json"))
        ImageIO.write(BufferedImage(40, 80, BufferedImage.TYPE_INT_RGB), "png", File(shots, "diffuse-1.png"))
        val set = ScreenSet(File("..").canonicalFile, shots, language)
        val facts = FigureFacts.of(set.of(ScreenKind.DIFFUSE), Mode.DIFFUSE, set::specOf)
        return facts to ParameterRows.of(Mode.DIFFUSE, facts, ReportTexts.of(language))
    }

    /** F(D) = 1/(1 + kq·D²), the shader's rule, with two decimals and [decimal] as the decimal sign. */
    private fun f(kq: Double, d: Double, decimal: Char) =
        "%.2f".format(Locale.ROOT, 1.0 / (1.0 + kq * d * d)).replace('.', decimal)

    @Test
    fun `a shot whose light was moved shows the moved light, its coefficients and F(D) under it`() {
        val (facts, table) = diffuse("moved")
        assertEquals(emptyList<String>(), facts.notes)
        assertTrue(facts.fromApp)
        assertEquals(texts.ownAppShot, facts.captionNote(texts))
        val f = 1.0 / (1.0 + 1.0 * 1.2 * 1.2) // kq = 1 in the fixture, the light 1.2 above the quad
        val expected = listOf("0,25", "0,70", "–", "–", "1,00", "1,00", "(0,50; 1,20; -0,30)")
        assertEquals(listOf(expected + "${"%.2f".format(f).replace('.', ',')} (D = 1,20)"), table.rows)
        assertEquals(texts.attenuationUnderLight, table.head.last())
    }

    @Test
    fun `a shot with two lights lists both in the table, light 1 first, and F(D) under each of them`() {
        val (facts, table) = diffuse("two-lights")
        assertEquals(emptyList<String>(), facts.notes, "the two-light state is what the lab takes")
        assertTrue(facts.fromApp)
        // The fixture: kq = 1, light 1 at (0.5; 1.2; -0.3), light 2 at (-0.8; 1.0; 0.4): D is each light's height.
        val under = "F(D₁) = ${f(1.0, 1.2, ',')} (D₁ = 1,20); F(D₂) = ${f(1.0, 1.0, ',')} (D₂ = 1,00)"
        assertEquals("F(D₁) = 0,41 (D₁ = 1,20); F(D₂) = 0,50 (D₂ = 1,00)", under, "the rule itself")
        val lights = "1: (0,50; 1,20; -0,30), 2: (-0,80; 1,00; 0,40)"
        val expected = listOf("0,25", "0,70", "–", "–", "1,00", "1,00", lights)
        assertEquals(listOf(expected + under), table.rows.map { row -> row.map { it.replace('\u00A0', ' ') } })
        val cell = table.rows.single().last()
        assertFalse(
            cell.contains(" =") || cell.contains("= "),
            "a narrow cell may break between lights, not at «=»: $cell"
        )
        val scene = facts.specs.single()!!.lab().scene
        assertEquals(2, scene.lightCount)
        assertEquals(1.5f, scene.lightIntensity(1))
    }

    @Test
    fun `in English the two lights' F(D) take the decimal point`() {
        val (facts, table) = diffuse("two-lights", ReportLanguage.EN)
        assertTrue(facts.fromApp)
        val under = "F(D₁) = ${f(1.0, 1.2, '.')} (D₁ = 1.20); F(D₂) = ${f(1.0, 1.0, '.')} (D₂ = 1.00)"
        assertEquals(under, table.rows.single().last().replace('\u00A0', ' '))
        assertEquals("1: (0.50; 1.20; -0.30), 2: (-0.80; 1.00; 0.40)", table.rows.single()[6])
    }

    private fun assertFallback(case: String, mentions: String) {
        val (facts, table) = diffuse(case)
        assertEquals(1, facts.notes.size, "$case: one line, got ${facts.notes}")
        val note = facts.notes.single()
        assertTrue(note.contains("diffuse-1.json") && note.contains(mentions), "$case: $note")
        assertFalse(note.contains('\n'), note)
        assertFalse(facts.fromApp)
        assertEquals("", facts.captionNote(texts), "$case: a device screenshot, not a simulated screen")
        // The start coefficients of Diffuse, and no light position: the picture may show it anywhere.
        assertEquals(listOf(listOf("0,30", "0,70", "–", "–", "1,00", "1,00", texts.lightNotRecorded)), table.rows)
        assertEquals(7, table.head.size)
    }

    @Test
    fun `a JSON that does not parse is one line and the fallback table`() = assertFallback("broken", "not JSON")

    @Test
    fun `a JSON naming another mode is one line and the fallback table`() = assertFallback("contradict", "SPECULAR")

    @Test
    fun `NaN or a huge number in the light is one line and the fallback table`() {
        assertFallback("garbage-light", "malformed or out of range")
        assertFallback("outside-box", "malformed or out of range")
    }

    @Test
    fun `wrong types and an infinite time are one line and the fallback table`() {
        assertFallback("garbage-types", "malformed or out of range")
        assertFallback("huge-time", "\"time\"")
    }
}
